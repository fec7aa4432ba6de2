#include "apps/scenario_options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>
#include <system_error>
#include <thread>

#include "apps/atomic_file.h"
#include "apps/provenance.h"
#include "scenarios/trial_io.h"

namespace dyadsim::apps {

CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ec != std::errc{} || ptr != end)
          return "expected an integer in [0, 18446744073709551615], got '" + scenarios::clip_value(text) + "'";
        return "";
      },
      "UINT64");
}

CLI::Validator finite_range(double lo, double hi) {
  std::ostringstream range;
  range << '[' << lo << ", " << hi << ']';
  return CLI::Validator(
      [lo, hi, r = range.str()](std::string& text) -> std::string {
        double v = 0.0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ec != std::errc{} || ptr != end || !std::isfinite(v) || v < lo || v > hi)
          return "expected a number in " + r + ", got '" + scenarios::clip_value(text) + "'";
        return "";
      },
      "NUMBER in " + range.str());
}

void ScenarioOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--scenario", file, "Scenario YAML file (default: built-in defaults, the paper's values)")
      ->check(CLI::Validator(
          [](std::string& text) { return text.empty() ? std::string("expected a file name, got ''") : std::string(); },
          "FILE"));
  cmd.add_option("--seed", seed, "Seed, overriding the scenario's")->check(seed_validator());
  cmd.add_option("--set", sets, "Override one value, key.path=value (repeatable, applied in order)");
}

scenarios::Scenario ScenarioOptions::resolve() const {
  scenarios::Scenario s = scenarios::resolve_scenario(file.value_or(std::filesystem::path{}), sets);
  if (seed) s.seed = *seed;  // any uint64, checked by seed_validator before CLI11 converts it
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
  std::ostringstream trial;
  scenarios::write_trial_json(log, s, trial);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(trial.str());
  j.update(provenance(s));  // what produced it; the Python module's trial json has none
  write_file_atomic(dir / "trial.json", [&](std::ostream& os) { os << j.dump(2) << '\n'; });
  if (!log.ok()) {
    if (log.diagnostics.diverged)
      std::cerr << "dyadsim " << command << ": the simulation diverged at t = " << log.diagnostics.time
                << " s: " << log.diagnostics.what << " (see trial.json)\n";
    else
      std::cerr << "dyadsim " << command << ": the simulation is unstable: " << log.diagnostics.what
                << " (see trial.json)\n";
    throw CLI::RuntimeError(3);
  }
}

}  // namespace dyadsim::apps
