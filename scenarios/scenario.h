// A scenario: everything one experiment needs, from the rig's physics to the protocol, and
// the seed every random stream derives from.
//
// Scenarios are layered and strict:
//   struct defaults  ←  a YAML scenario file  ←  `--set key.path=value`, in order,
// then validate() once. The YAML mirrors the structs as nested maps, and a key path is the
// name the validators use in their messages, e.g.
//   rig:
//     handle:
//       sector_radius: 0.074      # rig.handle.sector_radius
//   coupling:                     # Scenario::control.coupling
//     pid: {kp: 3000}
// Unknown keys, wrong types (a string for a number, a fraction for an integer, a list
// where a map belongs...), empty values and duplicate keys are errors; nothing is ignored.
// Every error is a ScenarioError naming the source (the file, or "--set <assignment>"),
// the key path, the offending value and what was expected.
//
// to_yaml writes the fully resolved scenario (every field) so that a run can save it
// beside its results; loading that text gives back the same scenario bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "agents/population.h"
#include "agents/robot.h"
#include "controllers/closed_loop.h"
#include "scenarios/task.h"
#include "sim/params.h"

namespace dyadsim::scenarios {

// Bad scenario input: unreadable file, bad YAML, unknown key, wrong type, invalid value.
struct ScenarioError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The experiment's protocol (paper, "Experimental protocols").
struct ProtocolParams {
  int dyads = 7;                 // >= 1, paper: 14 subjects
  int trials_per_condition = 2;  // >= 1, paper: the first is training, the rest analysed
  // [0, 1]: chance a dyad runs order a) HRP, ALONE, HFOP rather than b) HFOP, ALONE, HRP
  // (paper: drawn at random).
  double order_a_probability = 0.5;
  int robot_alone_trials = 7;    // >= 0: ROBOT_ALONE trials per experiment (paper silent on the count)

  // Throws std::invalid_argument naming "protocol.<field>" and the bad value.
  void validate() const;
};

// How the analysis reads a sample of choices (paper, "CHOICE Parts analysis" and
// "Intention predictor"; see analysis/choice.h for every definition).
struct AnalysisParams {
  double window = 2.0;               // s, (0, 10]: from the CHOICE start (paper: 2 s, fork at 1 s)
  double initiative_fraction = 0.3;  // (0, 1): X_TH / X_MAX (paper: 30 %)
  double completion_fraction = 0.9;  // (0, 1]: motion complete at this fraction of X_MAX (ours)
  double predictor_time = 0.9;       // s, (0, window]: analysis end for predictors (paper: 0.9 s)
  double grid_step = 0.05;           // s, (0, predictor_time]: t_start/t_stop grid step (ours)
  bool include_training = false;     // analyse training trials too (paper: second trial only)

  // Throws std::invalid_argument naming "analysis.<field>" and the bad value.
  void validate() const;
};

// The most ticks one trial may take, checked by Scenario::validate so that no value (a
// tiny rig.control_dt once asked for terabytes) asks for more than a machine holds: an
// hour at 1 kHz, whose samples (≈ 300 B a tick, kept for the analysis) take ≈ 1 GB.
inline constexpr double kMaxTrialTicks = 3.6e6;

struct Scenario {
  std::uint64_t seed = 1;               // every random stream is keyed by it
  sim::RigParams rig;                   // YAML: rig.*
  controllers::ControlParams control;   // YAML: coupling.* (top level, as validation names it)
  TaskParams task;                      // YAML: task.*
  ProtocolParams protocol;              // YAML: protocol.*
  AnalysisParams analysis;              // YAML: analysis.*
  agents::PopulationParams humans;      // YAML: humans.<trait>.mean / .sd
  agents::RobotParams robot;            // YAML: robot.* (names carry their units)

  // Validates every part, then what no part can check alone: the velocity filter's cutoff
  // against the Nyquist frequency of the control loop, and a trial's ticks against
  // kMaxTrialTicks. Throws std::invalid_argument naming the key path and
  // the bad value.
  void validate() const;
};

// Reads a scenario file over `base` and validates the result. Errors (ScenarioError) for a
// missing or unreadable file, an empty file, text that is not YAML, more than one YAML
// document, a top level that is not a map, and every key or value error described above;
// messages start with the path as given, e.g.
//   "paper.yaml: rig.handle.sector_radius: expected a number, got 'abc' (line 12)".
Scenario load_scenario_file(const std::filesystem::path& file, const Scenario& base = {});
// The same from text; `source_name` stands for the file name in messages.
Scenario load_scenario_string(std::string_view yaml, std::string_view source_name,
                              const Scenario& base = {});

// Applies one "key.path=value" (value parsed as a YAML scalar, or a flow list such as
// "[1,1,2]" for task.decision_weights). Does not validate: overrides may pass through
// invalid combinations, and the caller validates once after the last one. Throws
// ScenarioError starting "--set <assignment>: " for a missing '=', an unknown key or a
// value of the wrong type.
void apply_override(Scenario& scenario, std::string_view assignment);

// The whole layering: struct defaults ← `file` (skipped if empty) ← each of `overrides` in
// order, then validate(). A validation error is prefixed with the --set that last set the
// offending key, e.g. "--set task.x_max=-1: task.x_max must be finite and > 0 (got -1)",
// or with every --set if none set that key itself (the file alone was valid).
Scenario resolve_scenario(const std::filesystem::path& file,
                          std::span<const std::string> overrides);
// The same over a scenario already resolved, `base_name` standing for the file in
// messages (the Python module's Scenario.set, whose errors so read as the command line's).
Scenario resolve_scenario(const Scenario& base, std::string_view base_name, std::span<const std::string> overrides);

// One key's value, typed as the schema holds it (a decision scheme as its name). An
// unknown key is a ScenarioError "<source>: unknown key 'k' (did you mean ...)".
using ScenarioValue = std::variant<double, std::int64_t, std::uint64_t, bool, std::string, std::array<double, 3>>;
ScenarioValue scenario_value(const Scenario& scenario, std::string_view key, std::string_view source);

// The fully resolved scenario as YAML: a first comment line saying so, then every field as
// nested maps in scenario_keys() order, numbers in the shortest form that reads back to
// the same double (.inf, -.inf, .nan for the non-finite).
std::string to_yaml(const Scenario& scenario);

// Every key path, in schema order, e.g. "seed", "rig.handle.handle_radius", ...
std::vector<std::string> scenario_keys();

// A value as error messages echo it: whole up to 80 characters, else its first 80 and
// "... (N characters)". Every message that quotes user input cuts it with this.
std::string clip_value(std::string_view text);

}  // namespace dyadsim::scenarios
