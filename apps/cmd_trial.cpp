// dyadsim trial: one whole trial of a condition, logged.
#include <fstream>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "analysis/robot_fit.h"
#include "analysis/summary_json.h"
#include "apps/atomic_file.h"
#include "apps/batch_dir.h"
#include "apps/commands.h"
#include "apps/output_set.h"
#include "apps/samples_h5.h"
#include "apps/scenario_options.h"
#include "scenarios/agent_factory.h"
#include "scenarios/protocol.h"
#include "scenarios/samples_writer.h"
#include "scenarios/trial.h"
#include "scenarios/trial_io.h"

namespace dyadsim::apps {

namespace {

// The scenario and spec of trial `id` of replication r of a reproduce or batch folder,
// as that run simulated it: reproduce's scenario.resolved.yaml holds the fitted robot; a
// batch's holds the scenario before the fit, which rep_NNNN/summary.json's robot_fit gives.
std::pair<scenarios::Scenario, scenarios::TrialSpec> trial_of_run(const std::filesystem::path& run,
                                                                  const std::string& id, int r) {
  namespace fs = std::filesystem;
  const fs::path yaml = run / "scenario.resolved.yaml";
  if (!fs::exists(yaml)) throw std::invalid_argument("--run " + run.string() + ": no scenario.resolved.yaml");
  scenarios::Scenario sc = scenarios::load_scenario_file(yaml);
  if (fs::exists(run / "batch.json")) {
    const fs::path summary = replication_dir(run, r) / "summary.json";
    std::ifstream in(summary);
    if (!in) throw std::invalid_argument("--replication " + std::to_string(r) + ": no " + summary.string());
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in, nullptr, false);
    if (j.is_discarded()) throw std::invalid_argument(summary.string() + ": not JSON");
    // The fit as the run applied it, read back through summary.json's one reader (its reals
    // round-trip exactly).
    const analysis::RunSummary s = analysis::to_summary(j);
    if (s.run && s.run->robot_fit) {
      analysis::apply_fit(*s.run->robot_fit, sc.robot);
      sc.validate();
    }
  } else if (r != 0) {
    throw std::invalid_argument("--replication " + std::to_string(r) + ": " + run.string() +
                                " is not a batch folder (a reproduce folder holds replication 0)");
  }
  for (const scenarios::TrialSpec& t : scenarios::expand_protocol(sc.protocol, sc.seed, r))
    if (t.name() == id) return {sc, t};
  throw std::invalid_argument("--trial " + id + ": no such trial in " + run.string() +
                              "'s protocol (choices.csv's trial column names them, e.g. d00-t1-HFOP)");
}

}  // namespace

void add_trial_command(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::string condition = "HFOP";
    bool samples = false;
    bool scripted = false;
    std::string samples_format = "csv";
    int samples_gzip = 0;  // none: the fastest (docs/data.md)
    std::optional<std::filesystem::path> run;
    std::string trial;
    int replication = 0;
    std::filesystem::path out = "out/trial";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "trial", "Run one trial of a condition and write DIR/events.csv, DIR/trial.json,\n"
               "DIR/scenario.resolved.yaml and, with --samples, DIR/samples.csv at 1 kHz.");
  cmd->footer("Example: dyadsim trial --condition HRP --seed 3 --samples --out out/trial\n         dyadsim trial --run out/reproduce --trial d00-t5-HRP --samples --out out/d00-t5 (a trial reproduce analysed)");
  cmd->add_option("--condition", o->condition, "HFOP, HRP, ALONE or ROBOT_ALONE")
      ->check(CLI::IsMember({"HFOP", "HRP", "ALONE", "ROBOT_ALONE"}))
      ->capture_default_str();
  o->scenario.add_to(*cmd);
  cmd->add_flag("--samples", o->samples, "Also write every 1 kHz sample");
  cmd->add_option("--samples-format", o->samples_format,
                  "csv: samples.csv; h5: samples.h5, a dataset per column with its unit (docs/data.md)")
      ->check(CLI::IsMember({"csv", "h5"}))
      ->capture_default_str();
  cmd->add_option("--samples-gzip", o->samples_gzip,
                  "With --samples-format h5, its compression: 0 none (fastest), 1-9 shuffle and gzip at that level")
      ->check(CLI::Range(0, 9))
      ->capture_default_str();
  cmd->add_flag("--scripted", o->scripted, "Scripted agents on every handle instead of the human and robot models");
  CLI::Option* run = cmd->add_option("--run", o->run,
                                      "A reproduce or batch folder: regenerate one of its trials as it ran (with --trial)");
  CLI::Option* trial = cmd->add_option("--trial", o->trial, "With --run: the trial's id, as choices.csv names it");
  CLI::Option* rep = cmd->add_option("--replication", o->replication, "With --run on a batch: the replication")
                         ->check(CLI::Range(0, 1 << 30))
                         ->capture_default_str();
  run->needs(trial);
  trial->needs(run);
  rep->needs(run);
  for (const char* own : {"--scenario", "--seed", "--set", "--condition"}) run->excludes(cmd->get_option(own));
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->callback([o, cmd] {
    if (cmd->count("--samples-gzip") && !(o->samples && o->samples_format == "h5"))
      throw CLI::ValidationError("--samples-gzip", "only with --samples --samples-format h5");
    auto [s, spec] = o->run ? trial_of_run(*o->run, o->trial, o->replication)
                            : std::pair{o->scenario.resolve(), scenarios::TrialSpec{}};
    if (!o->run) spec = scenarios::single_trial(s.seed, *controllers::condition_from_string(o->condition));
    OutputSet out(o->out, "trial", scenarios::to_yaml(s) + (o->run ? "\n--trial " + spec.name() : ""));
    // The samples stream to the file as the trial runs (no memory for 120 000 rows), written
    // on a thread of their own (samples_writer.h); the file takes its name only once the
    // trial is known to be good.
    const bool h5 = o->samples_format == "h5";
    const std::filesystem::path samples = out / (h5 ? "samples.h5" : "samples.csv"),
                                partial = samples.string() + ".partial";
    std::ofstream samples_os;
    std::optional<SamplesH5File> samples_h5;
    std::optional<scenarios::SamplesWriter> writer;  // after its file: it stops first
    scenarios::TrialOptions options{.keep_samples = o->samples};
    if (o->samples) {
      if (h5) {
        samples_h5.emplace(partial, o->samples_gzip);
        writer.emplace([&samples_h5](const scenarios::Table& rows, bool) { samples_h5->append(rows); });
      } else {
        samples_os.open(partial, std::ios::binary | std::ios::trunc);
        if (!samples_os) throw std::runtime_error("cannot open " + partial.string() + " for writing");
        writer.emplace(scenarios::csv_rows(samples_os));
      }
      options.sample_sink = [&writer](const scenarios::TrialLog& chunk) { writer->push(chunk); };
    }
    const scenarios::TrialLog log = scenarios::run_trial(
        s, spec, scenarios::make_agents(s, o->scripted ? scenarios::AgentKind::kScripted : scenarios::AgentKind::kModel),
        options);
    if (o->samples) {
      writer->finish();
      if (h5) {
        samples_h5->close();
      } else {
        samples_os.close();
        if (!samples_os) throw std::runtime_error("error while writing " + partial.string());
      }
      if (!log.ok()) std::filesystem::remove(partial);  // a diverged or unstable trial writes no data
    }
    write_trial_head_set(log, s, out, "trial");
    write_file_atomic(out / "events.csv", [&](std::ostream& os) { scenarios::write_events_csv(log, os); });
    fault_point("trial", "samples");
    if (o->samples) std::filesystem::rename(partial, samples);
    out.commit();
    std::cout << "dyadsim trial: " << spec.name() << ", " << log.duration << " s simulated, "
              << log.events.size() << " events, written to " << o->out.string() << '\n';
  });
}

}  // namespace dyadsim::apps
