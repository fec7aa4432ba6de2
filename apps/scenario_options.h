// The options every scenario-driven command shares: --scenario F, --seed N and repeated
// --set key.path=value, layered as struct defaults ← file ← --set (in order).
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/trial.h"

namespace dyadsim::apps {

struct ScenarioOptions {
  std::optional<std::filesystem::path> file;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;

  void add_to(CLI::App& cmd);
  // Loads, overrides and validates; throws std::invalid_argument naming the key.
  scenarios::Scenario resolve() const;
};

// Option validators, for every numeric option of every command (CLI11's own Range lets
// NaN through and its unsigned parse wraps "-1"): the message names the value.
// A seed: an integer in [0, 2^64 - 1], digits only.
CLI::Validator seed_validator();
// A finite number in [lo, hi].
CLI::Validator finite_range(double lo, double hi);

// --jobs/-j: how many trials run at once (results never depend on it); default: the cores.
int default_jobs();
void add_jobs_option(CLI::App& cmd, int& jobs);

// Writes DIR/scenario.resolved.yaml: every value, defaults included.
void write_resolved_scenario(const scenarios::Scenario& s, const std::filesystem::path& dir);

// The head of every trial-running command's output: DIR/scenario.resolved.yaml and
// DIR/trial.json. A diverged or unstable (saturated) run stops here with exit code 3:
// reported, never written out as data.
void write_trial_head(const scenarios::TrialLog& log, const scenarios::Scenario& s, const std::filesystem::path& dir,
                      std::string_view command);

}  // namespace dyadsim::apps
