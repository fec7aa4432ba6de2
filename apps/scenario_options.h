// The options every scenario-driven command shares: --scenario F, --seed N and repeated
// --set key.path=value, layered as struct defaults ← file ← --set (in order).
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace dyadsim::apps {

struct ScenarioOptions {
  std::optional<std::filesystem::path> file;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;

  void add_to(CLI::App& cmd);
  // Loads, overrides and validates; throws std::invalid_argument naming the key.
  scenarios::Scenario resolve() const;
};

// Writes DIR/scenario.resolved.yaml: every value, defaults included.
void write_resolved_scenario(const scenarios::Scenario& s, const std::filesystem::path& dir);

}  // namespace dyadsim::apps
