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
// the key path, the offending value and what was expected; an invalid value is typed
// (ScenarioError::violation: key, value, rule).
//
// to_yaml writes the fully resolved scenario (every field) so that a run can save it
// beside its results; loading that text gives back the same scenario bit for bit. It is
// written by yaml-cpp's YAML::Emitter, every real as format_number's shortest text.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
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
#include "sim/field.h"
#include "sim/params.h"

namespace dyadsim::scenarios {

// Bad scenario input: unreadable file, bad YAML, unknown key, wrong type, invalid value.
// A value that breaks its declared range or a rule across fields carries it typed
// (`violation`: key, value, rule); the message is formatted from it, never parsed.
struct ScenarioError : std::invalid_argument {
  explicit ScenarioError(const std::string& message, std::string key = {})
      : std::invalid_argument(message), key(std::move(key)) {}
  ScenarioError(const std::string& source, sim::Violation v)
      : std::invalid_argument(source + ": " + v.text()), key(v.key), violation(std::move(v)) {}
  std::string key;                          // the key path it is about, empty for the whole document
  std::optional<sim::Violation> violation;  // set for an invalid value
};

// The experiment's protocol (paper, "Experimental protocols"); ranges in visit_fields.
struct ProtocolParams {
  int dyads = 7;                 // paper: 14 subjects
  int trials_per_condition = 2;  // paper: the first is training, the rest analysed
  // Chance a dyad runs order a) HRP, ALONE, HFOP rather than b) HFOP, ALONE, HRP (paper:
  // drawn at random).
  double order_a_probability = 0.5;
  int robot_alone_trials = 7;    // ROBOT_ALONE trials per experiment (paper silent on the count)

  // Throws sim::ParamError naming "protocol.<field>" and the bad value.
  void validate() const;
};

template <sim::params_of<ProtocolParams> P, class V>
void visit_fields(P& p, V&& v) {
  using sim::Range;
  v("dyads", {"", Range::at_least(1), "paper: 14 subjects, 7 dyads"}, p.dyads);
  v("trials_per_condition", {"", Range::at_least(1), "paper: two, the first for training"}, p.trials_per_condition);
  v("order_a_probability", {"", Range::closed(0.0, 1.0), "paper: the order drawn at random"}, p.order_a_probability);
  v("robot_alone_trials", {"", Range::at_least(0), "ours: the paper is silent on the count"}, p.robot_alone_trials);
}

// How the analysis reads a sample of choices (paper, "CHOICE Parts analysis" and
// "Intention predictor"; see analysis/choice.h for every definition).
struct AnalysisParams {
  double window = 2.0;               // from the CHOICE start (fork at 1 s)
  double initiative_fraction = 0.3;  // X_TH / X_MAX
  double completion_fraction = 0.9;  // motion complete at this fraction of X_MAX
  double predictor_time = 0.9;       // analysis end for predictors
  double grid_step = 0.05;           // t_start/t_stop grid step
  bool include_training = false;     // analyse training trials too (paper: second trial only)

  // Throws sim::ParamError naming "analysis.<field>" and the bad value.
  void validate() const;
};

template <sim::params_of<AnalysisParams> P, class V>
void visit_fields(P& p, V&& v) {
  using sim::Range;
  v("window", {"s", Range::left_open(0.0, 10.0), "paper: 2 s around the fork"}, p.window);
  v("initiative_fraction", {"", Range::open(0.0, 1.0), "paper: X_TH = 30 % of X_MAX"}, p.initiative_fraction);
  v("completion_fraction", {"", Range::left_open(0.0, 1.0), "ours: the motion's end, seen at 90 % of X_MAX"},
    p.completion_fraction);
  v("predictor_time", {"s", Range::left_open(0.0, 10.0), "paper: the analysis ends 0.9 s after the CHOICE start",
                       "<= analysis.window"},
    p.predictor_time);
  v("grid_step", {"s", Range::left_open(0.0, 10.0), "ours: fine against the 0.9 s analysis",
                  "<= analysis.predictor_time"},
    p.grid_step);
  v("include_training", {"", {}, "paper: the second trial only"}, p.include_training);
}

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

  // Every declared range (visit_fields), then what no part can check alone: the velocity
  // filter's cutoff against the Nyquist frequency of the control loop, a trial's ticks
  // against kMaxTrialTicks, the two initiative fractions. Throws sim::ParamError.
  void validate() const;
};

// The schema: every key of a Scenario, once, in the order the YAML shows them, as
// v(key_path, spec, field); each part's own visit_fields declares its fields. Loading,
// --set, get/set, emitting, validation, --keys and docs/scenario.md are derived from it.
template <sim::params_of<Scenario> S, class V>
void visit_fields(S& s, V&& v) {
  v("seed", sim::FieldSpec{"", {}, "ours: every random stream is keyed by it"}, s.seed);
  visit_fields(s.rig, sim::Prefixed{"rig.", v});
  visit_fields(s.control.coupling, sim::Prefixed{"coupling.", v});
  visit_fields(s.task, sim::Prefixed{"task.", v});
  visit_fields(s.protocol, sim::Prefixed{"protocol.", v});
  visit_fields(s.analysis, sim::Prefixed{"analysis.", v});
  visit_fields(s.humans, sim::Prefixed{"humans.", v});
  visit_fields(s.robot, sim::Prefixed{"robot.", v});
}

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
// offending key (ScenarioError::violation's), e.g.
// "--set task.x_max=-1: task.x_max = -1: must be in (0, inf) m",
// or with every --set if none set that key itself (the file alone was valid).
Scenario resolve_scenario(const std::filesystem::path& file,
                          std::span<const std::string> overrides);
// The same over a scenario already resolved, `base_name` standing for the file in
// messages (the Python module's Scenario.set, whose errors so read as the command line's).
Scenario resolve_scenario(const Scenario& base, std::string_view base_name, std::span<const std::string> overrides);

// One key's value, typed as the schema holds it (an int as std::int64_t, a decision scheme
// as its name).
using ScenarioValue = std::variant<double, std::int64_t, std::uint64_t, bool, std::string, std::array<double, 3>>;
// Get and set by key. An unknown key is a ScenarioError "<source>: unknown key 'k' (did you
// mean ...)"; set() also fails for a value of the wrong type (a number for a flag, a fraction
// for an integer, an unknown scheme). Neither validates: call validate() after the last set.
ScenarioValue get(const Scenario& scenario, std::string_view key, std::string_view source = "get");
void set(Scenario& scenario, std::string_view key, const ScenarioValue& value, std::string_view source = "set");
// A number key's value as a double (calibration's parameters); a ScenarioError otherwise.
double get_number(const Scenario& scenario, std::string_view key, std::string_view source = "get");
// Sets `key` from a value written as YAML (a scalar, or a flow list for
// task.decision_weights), as --set does; messages start with `source`.
void set_text(Scenario& scenario, std::string_view key, std::string_view yaml_value, std::string_view source);

// The fully resolved scenario as YAML: a first comment line saying so, then every field as
// nested maps in scenario_keys() order, numbers in the shortest form that reads back to
// the same double (.inf, -.inf, .nan for the non-finite).
std::string to_yaml(const Scenario& scenario);

// A value as to_yaml writes it ("0.074", "[1, 1, 1]", "balanced").
std::string to_text(const ScenarioValue& value);

// Every key path, in schema order, e.g. "seed", "rig.handle.handle_radius", ...
std::vector<std::string> scenario_keys();

// A value as error messages echo it: whole up to 80 characters, else its first 80 and
// "... (N characters)". Every message that quotes user input cuts it with this.
std::string clip_value(std::string_view text);

}  // namespace dyadsim::scenarios
