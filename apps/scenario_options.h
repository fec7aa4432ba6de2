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

// --jobs/-j: how many trials run at once (results never depend on it); default: the cores.
int default_jobs();
void add_jobs_option(CLI::App& cmd, int& jobs);

// Writes DIR/scenario.resolved.yaml: every value, defaults included.
void write_resolved_scenario(const scenarios::Scenario& s, const std::filesystem::path& dir);

// The head of every trial-running command's output: DIR/scenario.resolved.yaml and
// DIR/trial.json. A diverged run stops here with exit code 3: reported, never written out
// as data.
void write_trial_head(const scenarios::TrialLog& log, const scenarios::Scenario& s, const std::filesystem::path& dir,
                      std::string_view command);

}  // namespace dyadsim::apps
