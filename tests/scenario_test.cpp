#include "scenarios/scenario.h"
#include "scenarios/renamed_keys.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#ifndef DYADSIM_SOURCE_DIR
#define DYADSIM_SOURCE_DIR "/work/main"
#endif

namespace dyadsim::scenarios {
namespace {

using testing::HasSubstr;
using testing::Not;
using testing::ThrowsMessage;

// Constants, in one place.
constexpr std::size_t kKeyCount = 49 + 2 * agents::kTraitCount + 12;    // fields of a Scenario, counted by hand from the headers
constexpr int kSmokeChoices = 3;         // smoke.yaml: one fork of each decision type
constexpr double kOdd = 0.1 + 0.2;       // 0.30000000000000004: needs all 17 digits
const std::filesystem::path kScenarioDir = std::filesystem::path(DYADSIM_SOURCE_DIR) / "scenarios";
constexpr double kInf = std::numeric_limits<double>::infinity();

static_assert(std::is_base_of_v<std::invalid_argument, ScenarioError>);

// The message of the ScenarioError that f throws ("" and a failure if it does not).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than ScenarioError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "did not throw";
  return "";
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// A valid scenario with every field off its default, set directly (not through the
// schema), so that a field the schema forgot fails the round trip.
Scenario odd_scenario() {
  Scenario s;
  s.seed = std::numeric_limits<std::uint64_t>::max();
  auto& h = s.rig.handle;
  h.handle_radius = kOdd;
  h.sector_radius = 0.0741;
  h.capstan_radius = 1.0 / 300.0;
  h.rotor_inertia = 1.2345678901234567e-7;
  h.sector_inertia = 7.9e-5;
  h.stall_torque = 0.0167 * 1.1;
  h.cable_stiffness = 123456.789;
  h.cable_damping = 2.5;
  h.coulomb_friction = 3e-4;
  h.viscous_friction = 2e-7;
  h.encoder_counts_per_rev = 4096;
  h.force_noise_sd = 0.0123;
  h.force_bandwidth_hz = 333.3;
  s.rig.object.mass = 0.04 * 3.0 / 7.0;
  s.rig.object.damping = -0.0;  // a signed zero round-trips too
  s.rig.control_dt = 1.0 / 1500.0;
  s.rig.substeps = 3;
  s.rig.divergence_speed = 49.99;
  auto& pid = s.control.coupling.pid;
  pid.kp = 2999.5;
  pid.ki = 1e5 / 3.0;
  pid.kd = 6.9;
  pid.integral_limit = kInf;  // "no clamp", written .inf
  pid.output_limit = 2.5;
  s.control.coupling.velocity.cutoff_hz = 123.456;
  auto& t = s.task;
  t.scroll_speed = 0.0351;
  t.trial_duration = 100.1;
  t.choices_per_trial = 5;
  t.choice_straight = 0.7;
  t.fork_transition = 0.45;
  t.branch_hold = 2.9;
  t.merge_transition = 0.55;
  t.x_max = 5e-324;  // the smallest subnormal
  t.body_amplitude = 0.0149;
  t.green_below = 0.0049;
  t.red_above = 0.0101;
  t.decision_weights = {0.1, 0.2, 0.7};
  t.decision_scheme = DecisionScheme::kIndependent;
  s.protocol = {.dyads = 13, .trials_per_condition = 3, .order_a_probability = 1.0 / 3.0,
                .robot_alone_trials = 0};
  // Each trait's mean at its own fraction of its range, so a key bound to another trait
  // reads back another value.
  for (int i = 0; i < agents::kTraitCount; ++i) {
    const agents::TraitInfo& t = agents::trait_table()[i];
    s.humans.traits[i].mean = t.min + (t.max - t.min) * (0.21 + 0.031 * i);
    s.humans.traits[i].sd *= 1.0 / 3.0;
  }
  // Every robot field off its default, and no two alike.
  s.robot.force_threshold = 0.1 + 0.2;
  s.robot.hold_time = 0.19;
  s.robot.initiative_fraction = 0.27;
  s.robot.start_mean = 0.81;
  s.robot.start_sd = 0.13;
  s.robot.uninformed_wait = 0.33;
  s.robot.movement_time = 0.57;
  s.robot.body_stiffness = 160.5;
  s.robot.choice_stiffness = 410.25;
  s.robot.damping = 2.75;
  s.robot.lead = 0.085;
  s.robot.force_opposing_only = false;
  s.robot.initiative_fraction = 0.25;  // must equal analysis.initiative_fraction
  s.analysis = {.window = 1.9, .initiative_fraction = 0.25, .completion_fraction = 0.8,
                .predictor_time = 0.85, .grid_step = 0.025, .include_training = true};
  return s;
}

// Field-by-field, bitwise, listed independently of the schema on purpose.
void expect_same(const Scenario& a, const Scenario& b) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
#define DYADSIM_EXPECT_FIELD(f) EXPECT_EQ(bits(a.f), bits(b.f)) << #f
#define DYADSIM_EXPECT_INT(f) EXPECT_EQ(a.f, b.f) << #f
  DYADSIM_EXPECT_INT(seed);
  DYADSIM_EXPECT_FIELD(rig.handle.handle_radius);
  DYADSIM_EXPECT_FIELD(rig.handle.sector_radius);
  DYADSIM_EXPECT_FIELD(rig.handle.capstan_radius);
  DYADSIM_EXPECT_FIELD(rig.handle.rotor_inertia);
  DYADSIM_EXPECT_FIELD(rig.handle.sector_inertia);
  DYADSIM_EXPECT_FIELD(rig.handle.stall_torque);
  DYADSIM_EXPECT_FIELD(rig.handle.cable_stiffness);
  DYADSIM_EXPECT_FIELD(rig.handle.cable_damping);
  DYADSIM_EXPECT_FIELD(rig.handle.coulomb_friction);
  DYADSIM_EXPECT_FIELD(rig.handle.viscous_friction);
  DYADSIM_EXPECT_INT(rig.handle.encoder_counts_per_rev);
  DYADSIM_EXPECT_FIELD(rig.handle.force_noise_sd);
  DYADSIM_EXPECT_FIELD(rig.handle.force_bandwidth_hz);
  DYADSIM_EXPECT_FIELD(rig.object.mass);
  DYADSIM_EXPECT_FIELD(rig.object.damping);
  DYADSIM_EXPECT_FIELD(rig.control_dt);
  DYADSIM_EXPECT_INT(rig.substeps);
  DYADSIM_EXPECT_FIELD(rig.divergence_speed);
  DYADSIM_EXPECT_FIELD(control.coupling.pid.kp);
  DYADSIM_EXPECT_FIELD(control.coupling.pid.ki);
  DYADSIM_EXPECT_FIELD(control.coupling.pid.kd);
  DYADSIM_EXPECT_FIELD(control.coupling.pid.integral_limit);
  DYADSIM_EXPECT_FIELD(control.coupling.pid.output_limit);
  DYADSIM_EXPECT_FIELD(control.coupling.velocity.cutoff_hz);
  DYADSIM_EXPECT_FIELD(task.scroll_speed);
  DYADSIM_EXPECT_FIELD(task.trial_duration);
  DYADSIM_EXPECT_INT(task.choices_per_trial);
  DYADSIM_EXPECT_FIELD(task.choice_straight);
  DYADSIM_EXPECT_FIELD(task.fork_transition);
  DYADSIM_EXPECT_FIELD(task.branch_hold);
  DYADSIM_EXPECT_FIELD(task.merge_transition);
  DYADSIM_EXPECT_FIELD(task.x_max);
  DYADSIM_EXPECT_FIELD(task.body_amplitude);
  DYADSIM_EXPECT_FIELD(task.green_below);
  DYADSIM_EXPECT_FIELD(task.red_above);
  DYADSIM_EXPECT_FIELD(task.decision_weights[0]);
  DYADSIM_EXPECT_FIELD(task.decision_weights[1]);
  DYADSIM_EXPECT_FIELD(task.decision_weights[2]);
  DYADSIM_EXPECT_INT(task.decision_scheme);
  DYADSIM_EXPECT_INT(protocol.dyads);
  DYADSIM_EXPECT_INT(protocol.trials_per_condition);
  DYADSIM_EXPECT_FIELD(protocol.order_a_probability);
  DYADSIM_EXPECT_INT(protocol.robot_alone_trials);
  DYADSIM_EXPECT_FIELD(analysis.window);
  DYADSIM_EXPECT_FIELD(analysis.initiative_fraction);
  DYADSIM_EXPECT_FIELD(analysis.completion_fraction);
  DYADSIM_EXPECT_FIELD(analysis.predictor_time);
  DYADSIM_EXPECT_FIELD(analysis.grid_step);
  DYADSIM_EXPECT_INT(analysis.include_training);
  for (int i = 0; i < agents::kTraitCount; ++i) {
    DYADSIM_EXPECT_FIELD(humans.traits[i].mean);
    DYADSIM_EXPECT_FIELD(humans.traits[i].sd);
  }
  DYADSIM_EXPECT_FIELD(robot.force_threshold);
  DYADSIM_EXPECT_FIELD(robot.hold_time);
  DYADSIM_EXPECT_FIELD(robot.initiative_fraction);
  DYADSIM_EXPECT_FIELD(robot.start_mean);
  DYADSIM_EXPECT_FIELD(robot.start_sd);
  DYADSIM_EXPECT_FIELD(robot.uninformed_wait);
  DYADSIM_EXPECT_FIELD(robot.movement_time);
  DYADSIM_EXPECT_FIELD(robot.body_stiffness);
  DYADSIM_EXPECT_FIELD(robot.choice_stiffness);
  DYADSIM_EXPECT_FIELD(robot.damping);
  DYADSIM_EXPECT_FIELD(robot.lead);
  DYADSIM_EXPECT_INT(robot.force_opposing_only);
#undef DYADSIM_EXPECT_FIELD
#undef DYADSIM_EXPECT_INT
}

TEST(Scenario, DefaultsAreValid) {
  EXPECT_NO_THROW(Scenario{}.validate());
  EXPECT_NO_THROW(odd_scenario().validate());
  const ProtocolParams p;
  EXPECT_EQ(p.dyads, 7);
  EXPECT_EQ(p.trials_per_condition, 2);
  EXPECT_EQ(p.order_a_probability, 0.5);
  EXPECT_EQ(p.robot_alone_trials, 7);
  EXPECT_EQ(Scenario{}.seed, 1u);
}

TEST(Scenario, KeysAreEveryFieldInSchemaOrder) {
  const std::vector<std::string> keys = scenario_keys();
  ASSERT_EQ(keys.size(), kKeyCount);
  EXPECT_EQ(keys.front(), "seed");
  EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), keys.size());
  for (const char* k : {"rig.handle.sector_radius", "rig.substeps", "coupling.pid.kp",
                        "coupling.velocity.cutoff_hz", "task.decision_weights",
                        "task.decision_scheme", "protocol.robot_alone_trials"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
}

TEST(Scenario, PaperScenarioLoads) {
  const Scenario s = load_scenario_file(kScenarioDir / "paper.yaml");
  EXPECT_EQ(s.protocol.dyads, 7);
  EXPECT_EQ(s.protocol.trials_per_condition, 2);
  EXPECT_EQ(s.protocol.robot_alone_trials, 7);
  EXPECT_EQ(s.task.scroll_speed, 0.035);
  EXPECT_EQ(s.task.trial_duration, 120.0);
  EXPECT_EQ(s.task.choices_per_trial, 16);
  EXPECT_EQ(s.task.branch_hold, 3.0);
  EXPECT_EQ(s.task.x_max, 0.025);
  EXPECT_EQ(s.rig.object.mass, 0.040);
  EXPECT_EQ(s.rig.control_dt, 0.001);
  EXPECT_EQ(s.rig.handle.handle_radius, 0.09);
}

TEST(Scenario, SmokeScenarioIsSmallWithOneForkOfEachType) {
  const Scenario s = load_scenario_file(kScenarioDir / "smoke.yaml");
  EXPECT_EQ(s.protocol.dyads, 1);
  EXPECT_EQ(s.protocol.trials_per_condition, 2);
  EXPECT_EQ(s.protocol.robot_alone_trials, 1);
  EXPECT_LE(s.task.trial_duration, 30.0);
  EXPECT_EQ(s.task.choices_per_trial, kSmokeChoices);
  EXPECT_EQ(s.task.decision_scheme, DecisionScheme::kBalanced);
  EXPECT_GT(s.task.body_duration(), 0.0);
  const Task task = Task::generate(s.task, {s.seed, 0, 0, 0, sim::StreamPurpose::kTask});
  std::array<int, 3> count{};
  for (const Choice& c : task.choices()) ++count[static_cast<std::size_t>(c.type)];
  EXPECT_EQ(count, (std::array<int, 3>{1, 1, 1}));
}

// The arithmetic in smoke.yaml's and regress.yaml's opening comments.
TEST(Scenario, SmokeAndRegressCommentsGiveTheirBodyDuration) {
  const Scenario smoke = load_scenario_file(kScenarioDir / "smoke.yaml");
  EXPECT_NEAR(smoke.task.choice_duration(), 4.7, 1e-12);
  EXPECT_NEAR(smoke.task.body_duration(), 2.725, 1e-12);
  const Scenario regress = load_scenario_file(kScenarioDir / "regress.yaml");
  EXPECT_NEAR(regress.task.choice_duration(), 4.7, 1e-12);
  EXPECT_NEAR(regress.task.body_duration(), 3.11, 0.005);
}

// odd_scenario() with the extremes a double can take where the ranges allow them.
Scenario extreme_scenario() {
  Scenario s = odd_scenario();
  s.control.coupling.pid.kp = std::numeric_limits<double>::max();         // 1.7976931348623157e+308
  s.control.coupling.pid.output_limit = kInf;
  s.rig.handle.viscous_friction = std::numeric_limits<double>::min();   // 2.2250738585072014e-308
  s.task.body_amplitude = 0.0;
  s.task.decision_weights = {-0.0, 1e-300, 1e300};
  s.task.decision_scheme = DecisionScheme::kBalanced;  // odd_scenario has the other name
  return s;
}

TEST(Scenario, ResolvedYamlRoundTripsExactly) {
  for (Scenario s : {Scenario{}, odd_scenario(), extreme_scenario(), load_scenario_file(kScenarioDir / "paper.yaml")}) {
    apply_override(s, "task.red_above=0.30000000000000004");  // 0.1 + 0.2 needs 17 digits
    EXPECT_EQ(s.task.red_above, kOdd);
    const std::string text = to_yaml(s);
    const Scenario back = load_scenario_string(text, "resolved.yaml");
    EXPECT_EQ(to_yaml(back), text);
    expect_same(s, back);
  }
}

TEST(Scenario, ResolvedYamlListsEveryKeyNested) {
  const std::string text = to_yaml(odd_scenario());
  EXPECT_EQ(text.rfind("# ", 0), 0u);
  EXPECT_THAT(text.substr(0, text.find('\n')), HasSubstr("resolved"));
  EXPECT_THAT(text, HasSubstr("\nrig:\n  handle:\n    handle_radius: 0.30000000000000004\n"));
  EXPECT_THAT(text, HasSubstr("\ncoupling:\n  pid:\n"));
  EXPECT_THAT(text, HasSubstr("    integral_limit: .inf\n"));
  EXPECT_THAT(text, HasSubstr("\n  decision_weights: [0.1, 0.2, 0.7]  # SAME, ONE, OPPO\n"));
  EXPECT_THAT(text, HasSubstr("  decision_scheme: independent\n"));
  EXPECT_THAT(text, HasSubstr("seed: 18446744073709551615\n"));
  // The layout YAML::Emitter is set up for: one blank line before each of the 7 sections
  // and nowhere else, no quotes (every number plain), no trailing spaces, a final newline.
  std::size_t leaves = 0, blanks = 0;  // lines "name: value"; empty lines
  std::istringstream in(text);
  for (std::string line, previous = "#"; std::getline(in, line); previous = line) {
    if (!line.empty() && line[0] != '#' && line.back() != ':') ++leaves;
    if (line.empty()) ++blanks;
    if (previous.empty()) {
      EXPECT_TRUE(!line.empty() && line[0] != ' ' && line.back() == ':') << "after a blank line: " << line;
    }
  }
  EXPECT_EQ(leaves, kKeyCount);
  EXPECT_EQ(blanks, 7u);
  EXPECT_EQ(text.back(), '\n');
  for (const std::string& t : {text, to_yaml(extreme_scenario())})
    for (const char* bad : {"\"", "'", " \n"}) EXPECT_THAT(t, Not(HasSubstr(bad)));
}

TEST(Scenario, LayersApplyInOrder) {
  const Scenario file = load_scenario_string("task: {x_max: 0.02}\nseed: 9\n", "layer.yaml");
  EXPECT_EQ(file.task.x_max, 0.02);          // the file over the default
  EXPECT_EQ(file.task.branch_hold, TaskParams{}.branch_hold);  // untouched keys keep defaults
  EXPECT_EQ(file.seed, 9u);
  Scenario s = file;
  apply_override(s, "task.x_max=0.03");
  EXPECT_EQ(s.task.x_max, 0.03);             // --set over the file
  apply_override(s, "task.x_max=0.04");
  EXPECT_EQ(s.task.x_max, 0.04);             // a later --set over an earlier one
  EXPECT_EQ(s.seed, 9u);

  // A file over a base keeps the base where it says nothing.
  const Scenario over = load_scenario_string("seed: 3\n", "over.yaml", s);
  EXPECT_EQ(over.seed, 3u);
  EXPECT_EQ(over.task.x_max, 0.04);

  const std::filesystem::path smoke = kScenarioDir / "smoke.yaml";
  const std::vector<std::string> sets = {"task.choices_per_trial=2", "seed=5", "task.choices_per_trial=1"};
  const Scenario r = resolve_scenario(smoke, sets);
  EXPECT_EQ(r.task.choices_per_trial, 1);
  EXPECT_EQ(r.seed, 5u);
  EXPECT_EQ(r.task.trial_duration, load_scenario_file(smoke).task.trial_duration);
}

TEST(Scenario, ValuesReadByKeyAndOverridesResolvedOverAScenario) {
  Scenario base;
  base.task.x_max = 0.03;
  EXPECT_EQ(std::get<double>(get(base, "task.x_max", "get")), 0.03);
  EXPECT_EQ(std::get<std::int64_t>(get(base, "protocol.dyads", "get")), 7);
  EXPECT_EQ(std::get<std::uint64_t>(get(base, "seed", "get")), 1u);
  EXPECT_EQ(std::get<bool>(get(base, "robot.force_opposing_only", "get")), true);
  EXPECT_EQ(std::get<std::string>(get(base, "task.decision_scheme", "get")), "balanced");
  EXPECT_THAT([&] { get(base, "robot.force_treshold", "get"); },
              ThrowsMessage<ScenarioError>(HasSubstr("get: unknown key 'robot.force_treshold' (did you mean 'robot.force_threshold'?)")));
  const std::vector<std::string> sets = {"protocol.dyads=3"};
  const Scenario r = resolve_scenario(base, "mine", sets);
  EXPECT_EQ(r.protocol.dyads, 3);
  EXPECT_EQ(r.task.x_max, 0.03);
  const std::vector<std::string> bad = {"robot.hold_time=-1"};
  EXPECT_THAT([&] { resolve_scenario(base, "mine", bad); },
              ThrowsMessage<ScenarioError>(HasSubstr("--set robot.hold_time=-1: robot.hold_time")));
  Scenario invalid = base;
  invalid.task.x_max = -1;
  EXPECT_THAT([&] { resolve_scenario(invalid, "mine", {}); }, ThrowsMessage<ScenarioError>(HasSubstr("mine: task.x_max")));
}

// Every renamed key, wherever a key is read: its new name is a key, the old one an error
// naming both, from the file (with its line), --set, get and set alike.
TEST(Scenario, RenamedKeysAreErrorsNamingTheNewKey) {
  const std::vector<std::string> keys = scenario_keys();
  for (const RenamedKey& r : kRenamedKeys) {
    const std::string old_key(r.old_key), new_key(r.new_key);
    SCOPED_TRACE(old_key);
    EXPECT_EQ(std::count(keys.begin(), keys.end(), new_key), 1);
    EXPECT_EQ(std::count(keys.begin(), keys.end(), old_key), 0);
    const std::string what = old_key + ": renamed to " + new_key;
    const std::string leaf = old_key.substr(old_key.find('.') + 1);
    EXPECT_EQ(error_of([&] { load_scenario_string("seed: 2\nrobot:\n  " + leaf + ": 1\n", "old.yaml"); }),
              "old.yaml: " + what + " (line 3)");
    const std::vector<std::string> sets = {old_key + "=1"};
    EXPECT_EQ(error_of([&] { resolve_scenario({}, sets); }), "--set " + old_key + "=1: " + what);
    Scenario s;
    EXPECT_EQ(error_of([&] { get(s, old_key, "get"); }), "get: " + what);
    EXPECT_EQ(error_of([&] { set(s, old_key, 1.0, "set"); }), "set: " + what);
  }
}

TEST(Scenario, OverridesValidateOnlyAtTheEnd) {
  // 10 s cannot hold 16 choices, but the next --set makes room: only the end result counts.
  const std::vector<std::string> sets = {"task.trial_duration=10", "task.choices_per_trial=1"};
  EXPECT_NO_THROW(resolve_scenario({}, sets));
  Scenario s;
  apply_override(s, "task.decision_weights=[1,1,2]");
  apply_override(s, "task.decision_scheme='independent'");
  apply_override(s, " seed = +18446744073709551615");
  apply_override(s, "coupling.pid.output_limit=.inf");
  EXPECT_EQ(s.task.decision_weights, (std::array<double, 3>{1, 1, 2}));
  EXPECT_EQ(s.task.decision_scheme, DecisionScheme::kIndependent);
  EXPECT_EQ(s.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(s.control.coupling.pid.output_limit, kInf);
  EXPECT_NO_THROW(s.validate());
}

// ---- Bad input: every message names the source, the key and the value -------------

struct BadYaml {
  const char* name;
  const char* yaml;
  std::vector<std::string> expected;  // substrings of the message, after "bad.yaml: "
};

class ScenarioBadYaml : public testing::TestWithParam<BadYaml> {};

TEST_P(ScenarioBadYaml, IsRejectedNamingKeyAndValue) {
  const std::string msg = error_of([] { load_scenario_string(GetParam().yaml, "bad.yaml"); });
  EXPECT_EQ(msg.rfind("bad.yaml: ", 0), 0u) << msg;
  for (const std::string& e : GetParam().expected) EXPECT_THAT(msg, HasSubstr(e));
}

INSTANTIATE_TEST_SUITE_P(
    Scenario, ScenarioBadYaml,
    testing::Values(
        BadYaml{"TypoKey", "rig:\n  handle:\n    sector_radus: 0.1\n",
                {"unknown key 'rig.handle.sector_radus' (did you mean 'rig.handle.sector_radius'?)", "line 3"}},
        BadYaml{"UnknownSection", "control:\n  coupling: {}\n",
                {"unknown key 'control'", "seed, rig, coupling, task, protocol"}},
        BadYaml{"DottedKey", "rig.control_dt: 0.002\n", {"'rig.control_dt'", "nested maps"}},
        BadYaml{"StringForNumber", "task:\n  x_max: abc\n", {"task.x_max: expected a number, got 'abc'"}},
        BadYaml{"QuotedNumber", "task: {x_max: '0.01'}\n", {"task.x_max: expected a number, got the string '0.01'"}},
        BadYaml{"NegativeDuration", "task: {trial_duration: -5}\n", {"task.trial_duration", "-5"}},
        BadYaml{"NaN", "task: {x_max: .nan}\n", {"task.x_max", "nan"}},
        BadYaml{"Inf", "rig: {control_dt: .inf}\n", {"rig.control_dt = .inf: must be in [1e-05, 0.01] s"}},
        BadYaml{"InfGain", "coupling: {pid: {kp: .inf}}\n", {"coupling.pid.kp = .inf: must be in [0, inf) N/m"}},
        BadYaml{"NaNWeight", "task: {decision_weights: [1, .nan, 1]}\n", {"task.decision_weights[1]", "nan"}},
        BadYaml{"ListForMap", "rig: [1, 2]\n", {"rig: expected a map of handle, object", "got a list"}},
        BadYaml{"ScalarForMap", "task: 5\n", {"task: expected a map of scroll_speed", "got '5'"}},
        BadYaml{"MapForScalar", "seed: {a: 1}\n", {"seed: expected an integer >= 0, got a map"}},
        BadYaml{"ListForScalar", "rig: {object: {mass: [1]}}\n", {"rig.object.mass: expected a number, got a list"}},
        BadYaml{"EmptyValue", "protocol:\n  dyads:\n", {"protocol.dyads: expected an integer, got an empty value"}},
        BadYaml{"ProbabilityOutOfRange", "protocol: {order_a_probability: 1.5}\n",
                {"protocol.order_a_probability = 1.5: must be in [0, 1]"}},
        BadYaml{"NoDyads", "protocol: {dyads: 0}\n", {"protocol.dyads = 0: must be"}},
        BadYaml{"FractionalInt", "rig: {substeps: 2.5}\n", {"rig.substeps: expected an integer, got '2.5'"}},
        BadYaml{"FractionalChoices", "task: {choices_per_trial: 3.0}\n",
                {"task.choices_per_trial: expected an integer, got '3.0'"}},
        BadYaml{"IntOutOfRange", "rig: {substeps: 99999999999}\n", {"rig.substeps", "'99999999999' (out of range)"}},
        BadYaml{"NegativeSeed", "seed: -1\n", {"seed: expected an integer >= 0, got '-1'"}},
        BadYaml{"ShortWeights", "task: {decision_weights: [1, 2]}\n",
                {"task.decision_weights: expected a list of 3 numbers", "got a list of 2"}},
        BadYaml{"UnknownScheme", "task: {decision_scheme: random}\n",
                {"task.decision_scheme: expected one of balanced, independent, got 'random'"}},
        BadYaml{"AboveNyquist", "coupling: {velocity: {cutoff_hz: 600}}\n",
                {"coupling.velocity.cutoff_hz = 600: must be <= 1/(2 rig.control_dt) = 500 Hz"}},
        BadYaml{"DuplicateKey", "seed: 1\nseed: 2\n", {"duplicate key 'seed'", "line 2"}},
        BadYaml{"Empty", "", {"empty scenario"}},
        BadYaml{"CommentsOnly", "# nothing\n", {"empty scenario"}},
        BadYaml{"NotYaml", "{{{", {"not valid YAML", "line 1"}},
        BadYaml{"TopLevelScalar", "42\n", {"the top level must be a map", "got '42'"}},
        BadYaml{"TopLevelList", "- seed\n", {"the top level must be a map", "got a list"}},
        BadYaml{"TwoDocuments", "seed: 1\n---\nseed: 2\n", {"expected one YAML document, got 2"}}),
    [](const testing::TestParamInfo<BadYaml>& info) { return std::string(info.param.name); });

TEST(Scenario, BadFilesAreRejectedNamingTheFile) {
  const std::filesystem::path missing = std::filesystem::path(testing::TempDir()) / "missing.yaml";
  EXPECT_THAT(error_of([&] { load_scenario_file(missing); }),
              HasSubstr("missing.yaml: cannot read the scenario: no such file"));
  EXPECT_THAT(error_of([&] { load_scenario_file(testing::TempDir()); }), HasSubstr("is a directory"));
  const std::filesystem::path empty = write_temp("scenario_test_empty.yaml", "");
  EXPECT_THAT(error_of([&] { load_scenario_file(empty); }),
              HasSubstr("scenario_test_empty.yaml: empty scenario"));
  const std::filesystem::path garbage = write_temp("scenario_test_garbage.yaml", "{{{");
  EXPECT_THAT(error_of([&] { load_scenario_file(garbage); }),
              HasSubstr("scenario_test_garbage.yaml: not valid YAML"));
  const std::filesystem::path bad =
      write_temp("scenario_test_bad.yaml", "rig:\n  handle:\n    sector_radius: abc\n");
  EXPECT_THAT(error_of([&] { load_scenario_file(bad); }),
              HasSubstr("scenario_test_bad.yaml: rig.handle.sector_radius: expected a number, got 'abc' (line 3)"));
}

TEST(Scenario, BadOverridesAreRejectedNamingTheAssignment) {
  Scenario s;
  const auto set = [&](const char* a) { return error_of([&] { apply_override(s, a); }); };
  EXPECT_EQ(set("task.x_max"), "--set task.x_max: expected key.path=value (no '=')");
  EXPECT_THAT(set("=1"), HasSubstr("no key before '='"));
  EXPECT_EQ(set("task.x_mx=1"), "--set task.x_mx=1: unknown key 'task.x_mx' (did you mean 'task.x_max'?)");
  EXPECT_EQ(set("task.x_max=abc"), "--set task.x_max=abc: task.x_max: expected a number, got 'abc'");
  EXPECT_THAT(set("rig=1"), HasSubstr("'rig' is a group of keys"));
  EXPECT_THAT(set("rig.hndle.mass=1"), HasSubstr("unknown key 'rig.hndle.mass' (did you mean 'rig.handle'?)"));
  EXPECT_THAT(set("seed="), HasSubstr("--set seed=: seed: expected an integer >= 0, got an empty value"));
  EXPECT_THAT(set("seed=-3"), HasSubstr("seed: expected an integer >= 0, got '-3'"));
  EXPECT_THAT(set("task.decision_weights=[1,2"),
              HasSubstr("task.decision_weights: the value '[1,2' is not valid YAML"));
  EXPECT_THAT(set("task.decision_weights=[1,1,1,1]"), HasSubstr("got a list of 4"));
  EXPECT_THAT(set("task.decision_scheme=fair"), HasSubstr("got 'fair'"));
  expect_same(s, Scenario{});  // failed overrides change nothing
}

// Values that once ran silently (0 s of a 1e16 s trial), ended in std::bad_alloc or grew
// to gigabytes: refused before any run, naming the key and the value.
TEST(Scenario, TrialsTooLongForTheMachineAreRejected) {
  const auto resolve = [](std::vector<std::string> sets) { return error_of([&] { resolve_scenario({}, sets); }); };
  EXPECT_THAT(resolve({"task.trial_duration=1e16"}),
              HasSubstr("--set task.trial_duration=1e16: task.trial_duration = 1e+16: must be in (0, 3600] s"));
  EXPECT_THAT(resolve({"task.trial_duration=1e308"}), HasSubstr("task.trial_duration = 1e+308: must be"));
  EXPECT_THAT(resolve({"rig.control_dt=1e-12"}), HasSubstr("--set rig.control_dt=1e-12: rig.control_dt = 1e-12: must be in [1e-05, 0.01] s"));
  EXPECT_THAT(resolve({"rig.control_dt=1e-5"}),
              HasSubstr("--set rig.control_dt=1e-5: rig.control_dt = 1e-05: must be >= task.trial_duration / 3600000"));
  EXPECT_THAT(resolve({"task.choices_per_trial=2000000000"}), HasSubstr("task.choices_per_trial = 2000000000: must be in [0, 1000]"));
  EXPECT_THAT(resolve({"rig.object.mass=1e308"}), HasSubstr("--set rig.object.mass=1e308: rig.object.mass = 1e+308: must be in"));
  EXPECT_NO_THROW(resolve_scenario({}, std::vector<std::string>{"task.trial_duration=3600"}));
}

TEST(Scenario, TheInitiativeThresholdIsOneFactForTheRobotAndTheAnalysis) {
  // The paper's 30 % defines the partner's initiative for the robot and the first crossing
  // (1C) for the analysis: changing one alone would have them measure different things.
  const auto resolve = [](std::vector<std::string> sets) { return error_of([&] { resolve_scenario({}, sets); }); };
  EXPECT_THAT(resolve({"robot.initiative_fraction=0.4"}),
              HasSubstr("robot.initiative_fraction = 0.4: must be equal to analysis.initiative_fraction = 0.3"));
  EXPECT_THAT(resolve({"analysis.initiative_fraction=0.2"}),
              HasSubstr("robot.initiative_fraction = 0.3: must be equal to analysis.initiative_fraction = 0.2"));
  EXPECT_NO_THROW(resolve_scenario({}, std::vector<std::string>{"robot.initiative_fraction=0.4", "analysis.initiative_fraction=0.4"}));
}

TEST(Scenario, EchoedValuesAreCutTo80Characters) {
  const std::string value = "x" + std::string(5'000'000, '7'), assignment = "task.x_max=" + value;
  const std::string message = error_of([&] { resolve_scenario({}, std::vector<std::string>{assignment}); });
  EXPECT_EQ(message, "--set " + assignment.substr(0, 80) + "... (5000012 characters): task.x_max: expected a number, got '" +
                         value.substr(0, 80) + "... (5000001 characters)'");
  EXPECT_EQ(clip_value("short"), "short");
  EXPECT_EQ(clip_value(std::string(80, 'a')), std::string(80, 'a'));
  EXPECT_EQ(clip_value(std::string(81, 'a')), std::string(80, 'a') + "... (81 characters)");
}

TEST(Scenario, ValidationAfterOverridesBlamesTheOverride) {
  const std::vector<std::string> bad_x = {"seed=2", "task.x_max=-1"};
  EXPECT_EQ(error_of([&] { resolve_scenario({}, bad_x); }),
            "--set task.x_max=-1: task.x_max = -1: must be in (0, inf) m");
  // The message names capstan_radius, which no --set touched: blame them all.
  const std::vector<std::string> bad_sector = {"seed=2", "rig.handle.sector_radius=0.004"};
  EXPECT_THAT(error_of([&] { resolve_scenario(kScenarioDir / "smoke.yaml", bad_sector); }),
              HasSubstr("--set seed=2 --set rig.handle.sector_radius=0.004: rig.handle.capstan_radius = 0.005"));
  const std::vector<std::string> bad_weight = {"task.decision_weights=[1,-1,1]"};
  EXPECT_THAT(error_of([&] { resolve_scenario({}, bad_weight); }),
              HasSubstr("--set task.decision_weights=[1,-1,1]: task.decision_weights[1] = -1: must be in [0, inf)"));
}

}  // namespace
}  // namespace dyadsim::scenarios
