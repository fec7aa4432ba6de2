#include "apps/scenario_options.h"

#include <algorithm>
#include <iostream>
#include <thread>

#include "apps/atomic_file.h"
#include "scenarios/trial_io.h"

namespace dyadsim::apps {

void ScenarioOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--scenario", file, "Scenario YAML file (default: built-in defaults, the paper's values)");
  cmd.add_option("--seed", seed, "Seed, overriding the scenario's");
  cmd.add_option("--set", sets, "Override one value, key.path=value (repeatable, applied in order)");
}

scenarios::Scenario ScenarioOptions::resolve() const {
  scenarios::Scenario s = scenarios::resolve_scenario(file.value_or(std::filesystem::path{}), sets);
  if (seed) s.seed = *seed;  // the seed is any uint64: nothing to validate
  return s;
}

int default_jobs() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

void add_jobs_option(CLI::App& cmd, int& jobs) {
  cmd.add_option("--jobs,-j", jobs, "Trials run at once (results do not depend on it)")->check(CLI::Range(1, 1024));
}

void write_resolved_scenario(const scenarios::Scenario& s, const std::filesystem::path& dir) {
  write_file_atomic(dir / "scenario.resolved.yaml", [&](std::ostream& os) { os << scenarios::to_yaml(s); });
}

void write_trial_head(const scenarios::TrialLog& log, const scenarios::Scenario& s, const std::filesystem::path& dir,
                      std::string_view command) {
  std::filesystem::create_directories(dir);
  write_resolved_scenario(s, dir);
  write_file_atomic(dir / "trial.json", [&](std::ostream& os) { scenarios::write_trial_json(log, s, os); });
  if (!log.ok()) {
    std::cerr << "dyadsim " << command << ": the simulation diverged at t = " << log.diagnostics.time
              << " s: " << log.diagnostics.what << " (see trial.json)\n";
    throw CLI::RuntimeError(3);
  }
}

}  // namespace dyadsim::apps
