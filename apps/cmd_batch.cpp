// dyadsim batch: N independent replications of the paper's experiment, resumable, and
// their aggregate. Replication r draws every stream with r in its key, so results do not
// depend on how many run at once or in which order, and a rerun after an interruption
// skips what is done and ends with the same aggregate.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "analysis/batch.h"
#include "analysis/experiment.h"
#include "apps/atomic_file.h"
#include "apps/commands.h"
#include "apps/scenario_options.h"

namespace dyadsim::apps {

namespace {

std::filesystem::path replication_dir(const std::filesystem::path& out, int r) {
  char name[32];
  std::snprintf(name, sizeof name, "rep_%04d", r);
  return out / name;
}

}  // namespace

void add_batch_command(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    int replications = 20;
    int jobs = default_jobs();
    bool scripted = false;
    bool no_fit = false;
    std::filesystem::path out = "out/batch";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Run N replications of the paper's protocol (seeds derived from the scenario seed and the\n"
      "replication index) and aggregate them: DIR/rep_NNNN/{summary.json,choices.csv},\n"
      "DIR/aggregate.json (every summary figure's distribution; the fraction of replications\n"
      "reproducing each finding) and DIR/aggregate.md. Rerunning resumes: finished replications\n"
      "are kept, partial ones redone.");
  o->scenario.add_to(*cmd);
  cmd->add_option("--replications,-n", o->replications, "Replications")->check(CLI::Range(1, 100000))->capture_default_str();
  add_jobs_option(*cmd, o->jobs);
  cmd->add_flag("--no-robot-fit", o->no_fit, "Keep the scenario's robot start times");
  cmd->add_flag("--scripted", o->scripted, "Scripted agents on every handle");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->callback([o] {
    const scenarios::Scenario sc = o->scenario.resolve();
    std::filesystem::create_directories(o->out);
    write_resolved_scenario(sc, o->out);
    std::vector<analysis::ReplicationResult> reps;
    const auto t0 = std::chrono::steady_clock::now();
    int ran = 0;
    for (int r = 0; r < o->replications; ++r) {
      const auto dir = replication_dir(o->out, r);
      analysis::ReplicationResult rep;
      if (std::filesystem::exists(dir / "summary.json")) {
        std::ifstream in(dir / "summary.json");
        rep.summary = nlohmann::ordered_json::parse(in);  // done before: kept as it is
      } else {
        // Written in a partial folder, renamed when complete: a kill leaves no half result.
        const auto partial = std::filesystem::path(dir.string() + ".partial");
        std::filesystem::remove_all(partial);
        std::filesystem::create_directories(partial);
        const analysis::Reproduction run = analysis::reproduce(sc, o->scripted, o->jobs, !o->no_fit, r);
        if (!run.experiment.diverged.empty())
          std::cerr << "dyadsim batch: replication " << r << ": " << run.experiment.diverged.size()
                    << " trial(s) diverged and were not scored (see its summary.json)\n";
        write_file_atomic(partial / "choices.csv",
                          [&](std::ostream& os) { analysis::write_choices_csv(run.experiment.records, run.analysis, os); });
        write_file_atomic(partial / "summary.json", [&](std::ostream& os) { os << run.analysis.summary.dump(2) << '\n'; });
        std::filesystem::rename(partial, dir);
        rep.summary = run.analysis.summary;
        ++ran;
      }
      rep.findings = analysis::check_findings(rep.summary);
      reps.push_back(std::move(rep));
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << "dyadsim batch: " << r + 1 << "/" << o->replications << " done";
      if (ran > 0) std::cerr << ", " << s / ran << " s per replication, ETA " << s / ran * (o->replications - r - 1) << " s";
      std::cerr << '\n';
    }
    const nlohmann::ordered_json agg = analysis::aggregate(reps);
    write_file_atomic(o->out / "aggregate.json", [&](std::ostream& os) { os << agg.dump(2) << '\n'; });
    write_file_atomic(o->out / "aggregate.md", [&](std::ostream& os) { analysis::write_aggregate_md(agg, os); });
    analysis::write_aggregate_md(agg, std::cout);
  });
}

}  // namespace dyadsim::apps
