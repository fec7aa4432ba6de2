// dyadsim trial: one whole trial of a condition, logged.
#include <fstream>
#include <iostream>

#include "apps/atomic_file.h"
#include "apps/commands.h"
#include "apps/output_set.h"
#include "apps/scenario_options.h"
#include "scenarios/agent_factory.h"
#include "scenarios/trial.h"
#include "scenarios/trial_io.h"

namespace dyadsim::apps {

void add_trial_command(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::string condition = "HFOP";
    bool samples = false;
    bool scripted = false;
    std::filesystem::path out = "out/trial";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "trial", "Run one trial of a condition and write DIR/events.csv, DIR/trial.json,\n"
               "DIR/scenario.resolved.yaml and, with --samples, DIR/samples.csv at 1 kHz.");
  cmd->add_option("--condition", o->condition, "HFOP, HRP, ALONE or ROBOT_ALONE")
      ->check(CLI::IsMember({"HFOP", "HRP", "ALONE", "ROBOT_ALONE"}))
      ->capture_default_str();
  o->scenario.add_to(*cmd);
  cmd->add_flag("--samples", o->samples, "Also write every 1 kHz sample");
  cmd->add_flag("--scripted", o->scripted, "Scripted agents on every handle instead of the human and robot models");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->callback([o] {
    const scenarios::Scenario s = o->scenario.resolve();
    OutputSet out(o->out, "trial", scenarios::to_yaml(s));
    const auto spec = scenarios::single_trial(s.seed, *controllers::condition_from_string(o->condition));
    // The samples stream to the file as the trial runs (no memory for 120 000 rows); the
    // file takes its name only once the trial is known to be good.
    const std::filesystem::path samples = out / "samples.csv", partial = out / "samples.csv.partial";
    std::ofstream samples_os;
    scenarios::TrialOptions options{.keep_samples = o->samples};
    if (o->samples) {
      samples_os.open(partial, std::ios::binary | std::ios::trunc);
      if (!samples_os) throw std::runtime_error("cannot open " + partial.string() + " for writing");
      options.sample_sink = [&samples_os, header = true](const scenarios::TrialLog& chunk) mutable {
        scenarios::write_samples_csv_rows(chunk, samples_os, header);
        header = false;
      };
    }
    const scenarios::TrialLog log = scenarios::run_trial(
        s, spec, scenarios::make_agents(s, o->scripted ? scenarios::AgentKind::kScripted : scenarios::AgentKind::kModel),
        options);
    if (o->samples) {
      samples_os.close();
      if (!samples_os) throw std::runtime_error("error while writing " + partial.string());
      if (!log.ok()) std::filesystem::remove(partial);  // a diverged or unstable trial writes no data
    }
    write_trial_head_set(log, s, out, "trial");
    write_file_atomic(out / "events.csv", [&](std::ostream& os) { scenarios::write_events_csv(log, os); });
    fault_point("trial", "samples");
    if (o->samples) std::filesystem::rename(partial, samples);
    out.commit();
    std::cout << "dyadsim trial: " << o->condition << ", " << log.duration << " s simulated, "
              << log.events.size() << " events, written to " << o->out.string() << '\n';
  });
}

}  // namespace dyadsim::apps
