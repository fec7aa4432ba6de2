#include "scenarios/scenario.h"

#include "scenarios/scenario_text.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <concepts>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <type_traits>
#include <variant>

namespace dyadsim::scenarios {

namespace {

// ---- The schema ----------------------------------------------------------------------
// Every field of a Scenario, once, in the order the YAML and --help show them; the keys of
// a group stay contiguous. Loading, overriding, emitting and scenario_keys() are derived
// from this list. S is Scenario or const Scenario; v is called as v(key_path, field) with
// field a double, int, std::uint64_t, std::array<double, 3> or DecisionScheme.
// "humans.<trait><suffix>", built once per trait and kept for the program's life.
const std::string& trait_key(int i, std::string_view suffix) {
  static const auto keys = [] {
    std::array<std::array<std::string, 2>, agents::kTraitCount> k;
    for (int t = 0; t < agents::kTraitCount; ++t) {
      const std::string base = "humans." + std::string(agents::trait_table()[t].name);
      k[t] = {base + ".mean", base + ".sd"};
    }
    return k;
  }();
  return keys[i][suffix == ".mean" ? 0 : 1];
}

// "robot.<name>", kept for the program's life (names are string literals of robot.h).
const std::string& robot_key(const char* name) {
  static std::map<const char*, std::string> keys;
  static std::mutex m;
  std::lock_guard lock(m);
  auto [it, inserted] = keys.try_emplace(name);
  if (inserted) it->second = "robot." + std::string(name);
  return it->second;
}

template <class S, class V>
void visit_fields(S& s, V&& v) {
  v("seed", s.seed);
  auto& h = s.rig.handle;
  v("rig.handle.handle_radius", h.handle_radius);
  v("rig.handle.sector_radius", h.sector_radius);
  v("rig.handle.capstan_radius", h.capstan_radius);
  v("rig.handle.rotor_inertia", h.rotor_inertia);
  v("rig.handle.sector_inertia", h.sector_inertia);
  v("rig.handle.stall_torque", h.stall_torque);
  v("rig.handle.cable_stiffness", h.cable_stiffness);
  v("rig.handle.cable_damping", h.cable_damping);
  v("rig.handle.coulomb_friction", h.coulomb_friction);
  v("rig.handle.viscous_friction", h.viscous_friction);
  v("rig.handle.encoder_counts_per_rev", h.encoder_counts_per_rev);
  v("rig.handle.force_noise_sd", h.force_noise_sd);
  v("rig.handle.force_bandwidth_hz", h.force_bandwidth_hz);
  v("rig.object.mass", s.rig.object.mass);
  v("rig.object.damping", s.rig.object.damping);
  v("rig.control_dt", s.rig.control_dt);
  v("rig.substeps", s.rig.substeps);
  v("rig.divergence_speed", s.rig.divergence_speed);
  v("rig.saturation_limit", s.rig.saturation_limit);
  auto& pid = s.control.coupling.pid;
  v("coupling.pid.kp", pid.kp);
  v("coupling.pid.ki", pid.ki);
  v("coupling.pid.kd", pid.kd);
  v("coupling.pid.integral_limit", pid.integral_limit);
  v("coupling.pid.output_limit", pid.output_limit);
  v("coupling.velocity.cutoff_hz", s.control.coupling.velocity.cutoff_hz);
  auto& t = s.task;
  v("task.scroll_speed", t.scroll_speed);
  v("task.trial_duration", t.trial_duration);
  v("task.choices_per_trial", t.choices_per_trial);
  v("task.choice_straight", t.choice_straight);
  v("task.fork_transition", t.fork_transition);
  v("task.branch_hold", t.branch_hold);
  v("task.merge_transition", t.merge_transition);
  v("task.x_max", t.x_max);
  v("task.body_amplitude", t.body_amplitude);
  v("task.green_below", t.green_below);
  v("task.red_above", t.red_above);
  v("task.decision_weights", t.decision_weights);
  v("task.decision_scheme", t.decision_scheme);
  auto& p = s.protocol;
  v("protocol.dyads", p.dyads);
  v("protocol.trials_per_condition", p.trials_per_condition);
  v("protocol.order_a_probability", p.order_a_probability);
  v("protocol.robot_alone_trials", p.robot_alone_trials);
  auto& a = s.analysis;
  v("analysis.window", a.window);
  v("analysis.initiative_fraction", a.initiative_fraction);
  v("analysis.completion_fraction", a.completion_fraction);
  v("analysis.predictor_time", a.predictor_time);
  v("analysis.grid_step", a.grid_step);
  v("analysis.include_training", a.include_training);
  for (int i = 0; i < agents::kTraitCount; ++i) {
    v(trait_key(i, ".mean"), s.humans.traits[i].mean);
    v(trait_key(i, ".sd"), s.humans.traits[i].sd);
  }
  agents::visit_robot_params(s.robot, [&](const char* name, auto& field, const char*) { v(robot_key(name), field); });
}

// Key paths and the groups (maps) above them, derived from visit_fields.
struct Schema {
  std::vector<std::string> keys;  // schema order
  std::set<std::string> groups;   // every proper prefix: "rig", "rig.handle", ...

  bool is_key(std::string_view path) const {
    return std::find(keys.begin(), keys.end(), path) != keys.end();
  }
  bool is_group(std::string_view path) const { return groups.count(std::string(path)) > 0; }
  // Names directly under `group` ("" for the top level), in schema order, comma-separated.
  std::string children(std::string_view group) const {
    const std::string prefix = group.empty() ? "" : std::string(group) + ".";
    std::string out, last;
    for (const std::string& k : keys) {
      if (!k.starts_with(prefix)) continue;
      const std::string name = k.substr(prefix.size(), k.find('.', prefix.size()) - prefix.size());
      if (name != last) out += (out.empty() ? "" : ", ") + name;  // a group's keys are contiguous
      last = name;
    }
    return out;
  }
};

const Schema& schema() {
  static const Schema kSchema = [] {
    Schema s;
    Scenario dummy;
    visit_fields(dummy, [&](std::string_view key, auto&) {
      s.keys.emplace_back(key);
      for (std::size_t dot = key.find('.'); dot != std::string_view::npos; dot = key.find('.', dot + 1))
        s.groups.emplace(key.substr(0, dot));
    });
    return s;
  }();
  return kSchema;
}

// ---- Numbers as text (format_number: scenario_text.h) ------------------------------

// A YAML 1.2 core-schema float or int: [-+]digits[.digits][e[-+]digits], .5, 1.,
// [-+].inf, .nan. Not "nan", "inf", hex or digit separators.
std::optional<double> to_double(std::string_view s) {
  const bool negative = s.starts_with('-');
  const std::string_view body = s.substr(negative || s.starts_with('+') ? 1 : 0);
  if (body == ".inf" || body == ".Inf" || body == ".INF")
    return negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (body.empty() || !(std::isdigit(static_cast<unsigned char>(body[0])) || body[0] == '.'))
    return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  if (ec != std::errc{} || ptr != body.data() + body.size()) return std::nullopt;
  return negative ? -v : v;
}

// ---- Errors --------------------------------------------------------------------------

// Where a value came from, for messages: "<source>: <key>: <what> (line N)".
struct Where {
  std::string source;  // file name or "--set <assignment>"
  std::string key;     // key path, empty for errors about the whole document
  int line = -1;       // 0-based line in the source, -1 if none
};

// A value or name as messages quote it, cut like every echoed value.
std::string quote(std::string_view text) { return "'" + clip_value(text) + "'"; }

[[noreturn]] void fail(const Where& w, const std::string& what) {
  std::string msg = w.source + ": " + (w.key.empty() ? "" : clip_value(w.key) + ": ") + what;
  if (w.line >= 0) msg += " (line " + std::to_string(w.line + 1) + ")";
  throw ScenarioError(msg);
}

// What a node is, for "got ...": a quoted or tagged scalar is a string, not a number.
std::string describe(const YAML::Node& n) {
  if (n.IsNull()) return "an empty value";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return (n.Tag() == "?" ? "" : "the string ") + quote(n.Scalar());
}

// The known key or group nearest to `path`, if near enough to be a likely typo.
std::string closest_name(const std::string& path) {
  const Schema& sch = schema();
  if (path.size() > 200) return "";  // no key is that long; spare the quadratic distance
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, path.size() / 4) + 1;
  auto consider = [&](const std::string& candidate) {
    const std::size_t d = edit_distance(path, candidate);
    if (d < best_distance) best_distance = d, best = candidate;
  };
  for (const std::string& k : sch.keys) consider(k);
  for (const std::string& g : sch.groups) consider(g);
  return best;
}

// "unknown key 'x' (did you mean 'y'?)", or else the names allowed where it went wrong.
[[noreturn]] void fail_unknown(Where w, const std::string& path) {
  const Schema& sch = schema();
  // The first component that is not a group: "rig.hndle" in "rig.hndle.x".
  std::string parent;
  std::size_t dot = path.find('.');
  for (; dot != std::string::npos && sch.is_group(path.substr(0, dot)); dot = path.find('.', dot + 1))
    parent = path.substr(0, dot);
  std::string best = closest_name(path);
  if (best.empty()) best = closest_name(path.substr(0, dot));
  std::string msg = "unknown key " + quote(path);
  msg += !best.empty() ? " (did you mean '" + best + "'?)"
                       : " (expected one of " + sch.children(parent) +
                             (parent.empty() ? "" : " under " + parent) + ")";
  w.key.clear();
  fail(w, msg);
}

// ---- Values --------------------------------------------------------------------------
// One parser per field type: it checks the node's kind and text and reports the key, the
// value and what was expected. Numbers must be plain scalars: "1.5" in quotes is a string.

std::string plain_scalar(const YAML::Node& n, const Where& w, const std::string& expected) {
  if (!n.IsScalar() || n.Tag() != "?") fail(w, "expected " + expected + ", got " + describe(n));
  return n.Scalar();
}

void parse(const YAML::Node& n, const Where& w, double& out) {
  const std::string text = plain_scalar(n, w, "a number");
  const std::optional<double> v = to_double(text);
  if (!v) fail(w, "expected a number, got " + quote(text));
  out = *v;
}

// int fields and the std::uint64_t seed: a fraction, an exponent or a value out of range fails.
template <std::integral T>
void parse(const YAML::Node& n, const Where& w, T& out) {
  const std::string expected = std::is_signed_v<T> ? "an integer" : "an integer >= 0";
  const std::string text = plain_scalar(n, w, expected);
  std::string_view digits = text;
  if (digits.size() > 1 && digits[0] == '+' && std::isdigit(static_cast<unsigned char>(digits[1])))
    digits.remove_prefix(1);
  T v{};
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec != std::errc{} || ptr != digits.data() + digits.size()) {
    const bool too_big = ec == std::errc::result_out_of_range;
    fail(w, "expected " + expected + ", got " + quote(text) + (too_big ? " (out of range)" : ""));
  }
  out = v;
}

void parse(const YAML::Node& n, const Where& w, bool& out) {
  const std::string text = plain_scalar(n, w, "true or false");
  if (text == "true") out = true;
  else if (text == "false") out = false;
  else fail(w, "expected true or false, got " + quote(text));
}

void parse(const YAML::Node& n, const Where& w, std::array<double, 3>& out) {
  const std::string expected = "a list of 3 numbers [SAME, ONE, OPPO]";
  if (!n.IsSequence()) fail(w, "expected " + expected + ", got " + describe(n));
  if (n.size() != 3) fail(w, "expected " + expected + ", got a list of " + std::to_string(n.size()));
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    static constexpr std::array<const char*, 3> kIndex = {"[0]", "[1]", "[2]"};
    parse(n[i], {w.source, w.key + kIndex[i], w.line}, v[i]);
  }
  out = v;
}

void parse(const YAML::Node& n, const Where& w, DecisionScheme& out) {
  const std::string expected = "one of " + std::string(to_string(DecisionScheme::kBalanced)) + ", " +
                               std::string(to_string(DecisionScheme::kIndependent));
  if (!n.IsScalar()) fail(w, "expected " + expected + ", got " + describe(n));
  const std::optional<DecisionScheme> d = decision_scheme_from_string(n.Scalar());
  if (!d) fail(w, "expected " + expected + ", got " + quote(n.Scalar()));
  out = *d;
}

// Parses `node` into the field at `key`, a key of the schema.
void assign(Scenario& s, std::string_view key, const YAML::Node& node, const Where& w) {
  visit_fields(s, [&](std::string_view name, auto& field) {
    if (name == key) parse(node, w, field);
  });
}

std::string emit(double v) { return format_number(v); }
std::string emit(bool v) { return v ? "true" : "false"; }
std::string emit(std::integral auto v) { return std::to_string(v); }
std::string emit(DecisionScheme d) { return std::string(to_string(d)); }
std::string emit(const std::array<double, 3>& w) {
  return "[" + format_number(w[0]) + ", " + format_number(w[1]) + ", " + format_number(w[2]) +
         "]  # SAME, ONE, OPPO";
}

// ---- Documents -----------------------------------------------------------------------

// Walks a map of the document at `prefix` (a group, "" for the top level), assigning
// every key it holds; anything not in the schema is an error.
void walk(const YAML::Node& map, const std::string& prefix, Scenario& s, const std::string& source) {
  const Schema& sch = schema();
  std::set<std::string> seen;
  for (const auto& kv : map) {
    Where w{source, prefix, kv.first.Mark().line};
    if (!kv.first.IsScalar()) fail(w, "expected a key name, got " + describe(kv.first));
    const std::string& name = kv.first.Scalar();
    const std::string path = prefix.empty() ? name : prefix + "." + name;
    if (!seen.insert(name).second) fail({source, "", w.line}, "duplicate key " + quote(path));
    if (name.find('.') != std::string::npos && (sch.is_key(path) || sch.is_group(path)))
      fail({source, "", w.line}, "key " + quote(name) + " must be written as nested maps, not dotted");
    w.key = path;
    if (sch.is_key(path)) {
      assign(s, path, kv.second, w);
    } else if (sch.is_group(path)) {
      if (!kv.second.IsMap())
        fail(w, "expected a map of " + sch.children(path) + ", got " + describe(kv.second));
      walk(kv.second, path, s, source);
    } else {
      fail_unknown(w, path);
    }
  }
}

// The key of "key=value" (all of it if there is no '='), without surrounding spaces.
std::string override_key(std::string_view assignment) {
  std::string_view s = assignment.substr(0, assignment.find('='));
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return std::string(s);
}

// The key path a validation message starts with: the longest key followed by the end, a
// space, '[', ':' or '='. Empty if none.
std::string key_named_by(std::string_view message) {
  std::string best;
  for (const std::string& k : schema().keys) {
    if (message.substr(0, k.size()) != k || k.size() <= best.size()) continue;
    const bool ends = message.size() == k.size();
    if (ends || std::string_view(" [:=").find(message[k.size()]) != std::string_view::npos) best = k;
  }
  return best;
}

}  // namespace

Scenario load_scenario_string(std::string_view yaml, std::string_view source_name, const Scenario& base) {
  const Where doc{std::string(source_name), "", -1};
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(std::string(yaml));
  } catch (const YAML::Exception& e) {
    fail(doc, "not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ", column " +
                  std::to_string(e.mark.column + 1) + ")");
  }
  const std::string top = "a map of " + schema().children("");
  if (docs.empty() || (docs.size() == 1 && docs[0].IsNull())) fail(doc, "empty scenario: expected " + top);
  if (docs.size() > 1) fail(doc, "expected one YAML document, got " + std::to_string(docs.size()));
  if (!docs[0].IsMap()) fail(doc, "the top level must be " + top + ", got " + describe(docs[0]));
  Scenario s = base;
  walk(docs[0], "", s, doc.source);
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(doc.source + ": " + e.what());
  }
  return s;
}

Scenario load_scenario_file(const std::filesystem::path& file, const Scenario& base) {
  const Where w{file.string(), "", -1};
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail(w, "cannot read the scenario: no such file");
  if (std::filesystem::is_directory(file, ec)) fail(w, "cannot read the scenario: it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(w, "cannot open the scenario for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(w, "error while reading the scenario");
  return load_scenario_string(text.str(), w.source, base);
}

void apply_override(Scenario& scenario, std::string_view assignment) {
  const Schema& sch = schema();
  Where w{"--set " + clip_value(assignment), "", -1};
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) fail(w, "expected key.path=value (no '=')");
  const std::string key = override_key(assignment);
  if (key.empty()) fail(w, "expected key.path=value (no key before '=')");
  if (sch.is_group(key))
    fail(w, quote(key) + " is a group of keys, not a value: set one of " + sch.children(key) + " under it");
  if (!sch.is_key(key)) fail_unknown(w, key);
  w.key = key;
  const std::string text(assignment.substr(eq + 1));
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(w, "the value " + quote(text) + " is not valid YAML: " + e.msg);
  }
  assign(scenario, key, node, w);
}

Scenario resolve_scenario(const std::filesystem::path& file, std::span<const std::string> overrides) {
  return resolve_scenario(file.empty() ? Scenario{} : load_scenario_file(file), file.empty() ? "defaults" : file.string(),
                          overrides);
}

Scenario resolve_scenario(const Scenario& base, std::string_view base_name, std::span<const std::string> overrides) {
  Scenario s = base;
  for (const std::string& a : overrides) apply_override(s, a);
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    // Blame the last --set of the key the message names; else all of them, since the
    // file (or the defaults) validated alone.
    const std::string key = key_named_by(e.what());
    std::string source;
    for (auto it = overrides.rbegin(); it != overrides.rend() && source.empty(); ++it)
      if (!key.empty() && override_key(*it) == key) source = "--set " + clip_value(*it);
    if (source.empty())
      for (const std::string& a : overrides) source += (source.empty() ? "--set " : " --set ") + clip_value(a);
    if (source.empty()) source = base_name;
    throw ScenarioError(source + ": " + e.what());
  }
  return s;
}

ScenarioValue scenario_value(const Scenario& scenario, std::string_view key, std::string_view source) {
  std::optional<ScenarioValue> out;
  visit_fields(scenario, [&](std::string_view name, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    if (name != key) return;
    if constexpr (std::is_same_v<T, DecisionScheme>) out = std::string(to_string(field));
    else if constexpr (std::is_same_v<T, int>) out = std::int64_t{field};
    else out = field;
  });
  if (!out) fail_unknown({std::string(source), "", -1}, std::string(key));
  return *out;
}

std::string to_yaml(const Scenario& scenario) {
  std::string out =
      "# dyadsim scenario, fully resolved (struct defaults <- scenario file <- --set): every key.\n";
  std::vector<std::string_view> open;  // the maps holding the previous key
  visit_fields(scenario, [&](std::string_view key, const auto& value) {
    std::vector<std::string_view> parts;  // "rig", "handle", "sector_radius"
    for (std::size_t start = 0, dot = 0; dot != std::string_view::npos; start = dot + 1) {
      dot = key.find('.', start);
      parts.push_back(key.substr(start, dot - start));
    }
    const std::string_view leaf = parts.back();
    parts.pop_back();
    std::size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common]) ++common;
    if (common == 0 && !parts.empty()) out += '\n';  // a blank line before each section
    for (std::size_t d = common; d < parts.size(); ++d)
      out += std::string(2 * d, ' ') + std::string(parts[d]) + ":\n";
    out += std::string(2 * parts.size(), ' ') + std::string(leaf) + ": " + emit(value) + "\n";
    open = std::move(parts);
  });
  return out;
}

std::vector<std::string> scenario_keys() { return schema().keys; }

}  // namespace dyadsim::scenarios
