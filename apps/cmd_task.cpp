// dyadsim task: the path of one trial, as a CSV to inspect and plot.
#include <iostream>
#include <sstream>

#include "apps/atomic_file.h"
#include "apps/commands.h"
#include "apps/output_set.h"
#include "apps/scenario_options.h"
#include "scenarios/protocol.h"
#include "scenarios/task.h"

namespace dyadsim::apps {

void add_task_command(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    double dt = 0.01;
    std::filesystem::path out = "out/task";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "task", "Write the path of a trial (DIR/path.csv: time; centre, left and right path positions;\n"
              "segment kind; choice index; decision type; each subject's highlight).");
  cmd->footer("Example: dyadsim task --seed 3 --dt 0.005 --out out/task");
  o->scenario.add_to(*cmd);
  cmd->add_option("--dt", o->dt, "Sampling period of the CSV, s")->check(finite_range(1e-4, 3600))->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->callback([o] {
    const scenarios::Scenario s = o->scenario.resolve();
    const scenarios::TrialSpec spec = scenarios::single_trial(s.seed, controllers::Condition::kHfop);
    const scenarios::Task task = scenarios::Task::generate(s.task, spec.key(sim::StreamPurpose::kTask));
    if (const double rows = s.task.trial_duration / o->dt; rows > scenarios::kMaxTrialTicks) {  // before any file
      std::ostringstream msg;
      msg << "--dt " << o->dt << ": a " << s.task.trial_duration << " s path would take " << rows
          << " rows, more than " << scenarios::kMaxTrialTicks;
      throw std::invalid_argument(msg.str());
    }
    OutputSet out(o->out, "task", scenarios::to_yaml(s));
    write_resolved_scenario(s, out.dir());
    write_file_atomic(out / "path.csv", [&](std::ostream& os) { scenarios::write_path_csv(task, o->dt, os); });
    out.commit();
    std::cout << "dyadsim task: " << task.choices().size() << " choices in " << s.task.trial_duration
              << " s, written to " << (o->out / "path.csv").string() << '\n';
  });
}

}  // namespace dyadsim::apps
