#include "scenarios/scenario.h"

#include "scenarios/renamed_keys.h"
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
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <type_traits>
#include <utility>
#include <variant>

namespace dyadsim::scenarios {

namespace {

// ---- The schema (visit_fields, scenario.h) ------------------------------------------
// Key paths and the groups (maps) above them, derived from visit_fields; a group's keys
// are contiguous.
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
    visit_fields(dummy, [&](std::string_view key, const sim::FieldSpec&, auto&) {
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
  throw ScenarioError(msg, w.key);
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

// "unknown key 'x' (did you mean 'y'?)", or else the names allowed where it went wrong; a
// renamed key is "x: renamed to y" (renamed_keys.h).
[[noreturn]] void fail_unknown(Where w, const std::string& path) {
  if (const std::optional<std::string_view> to = renamed_to(path)) fail({w.source, path, w.line}, renamed_text(*to));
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
  visit_fields(s, [&](std::string_view name, const sim::FieldSpec&, auto& field) {
    if (name == key) parse(node, w, field);
  });
}

// ---- Writing (to_yaml, to_text) ----------------------------------------------------
// One value as a YAML node. A double goes in as format_number's text, the shortest that
// reads back to it: the Emitter's own would be 17 digits (0.1 as 0.10000000000000001).
void emit(YAML::Emitter& out, double v) { out << format_number(v); }
void emit(YAML::Emitter& out, bool v) { out << v; }  // true, false
void emit(YAML::Emitter& out, std::integral auto v) { out << v; }
void emit(YAML::Emitter& out, DecisionScheme d) { out << std::string(to_string(d)); }
void emit(YAML::Emitter& out, const std::string& name) { out << name; }
void emit(YAML::Emitter& out, const std::array<double, 3>& w) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : w) emit(out, v);
  out << YAML::EndSeq;
}

// The Emitter's text; an Emitter error here is a bug of the writer, not bad input.
std::string emitted(const YAML::Emitter& out) {
  if (!out.good()) throw std::logic_error("scenario YAML writer: " + out.GetLastError());
  return out.c_str();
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

// ---- Typed values (get / set) --------------------------------------------------------

std::string kind_of(const ScenarioValue& v) {
  static constexpr std::array<const char*, 6> kKinds = {"a number", "an integer", "an integer >= 0",
                                                        "true or false", "a name", "a list of 3 numbers"};
  return kKinds[v.index()];
}

// Stores `value` into a field of type T, or fails naming what T takes.
template <class T>
void store(T& field, const ScenarioValue& value, const Where& w) {
  const auto wrong = [&](const std::string& expected) {
    fail(w, "expected " + expected + ", got " + kind_of(value));
  };
  const double* d = std::get_if<double>(&value);
  const std::int64_t* i = std::get_if<std::int64_t>(&value);
  const std::uint64_t* u = std::get_if<std::uint64_t>(&value);
  if constexpr (std::is_same_v<T, double>) {
    if (d) field = *d;
    else if (i) field = static_cast<double>(*i);
    else if (u) field = static_cast<double>(*u);
    else wrong("a number");
  } else if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    // A whole double in T's range is taken as that integer (calibration steps by doubles).
    const std::string expected = std::is_signed_v<T> ? "an integer" : "an integer >= 0";
    if (i && std::in_range<T>(*i)) field = static_cast<T>(*i);
    else if (u && std::in_range<T>(*u)) field = static_cast<T>(*u);
    else if (d && std::trunc(*d) == *d && *d >= static_cast<double>(std::numeric_limits<T>::min()) &&
             *d < std::ldexp(1.0, std::numeric_limits<T>::digits))
      field = static_cast<T>(*d);
    else fail(w, "expected " + expected + ", got " + (d ? format_number(*d) : i ? std::to_string(*i) : u ? std::to_string(*u) : kind_of(value)));
  } else if constexpr (std::is_same_v<T, bool>) {
    if (const bool* b = std::get_if<bool>(&value)) field = *b;
    else wrong("true or false");
  } else if constexpr (std::is_same_v<T, std::array<double, 3>>) {
    if (const auto* a = std::get_if<std::array<double, 3>>(&value)) field = *a;
    else wrong("a list of 3 numbers [SAME, ONE, OPPO]");
  } else {
    static_assert(std::is_same_v<T, DecisionScheme>);
    const std::string expected = "one of " + std::string(to_string(DecisionScheme::kBalanced)) + ", " +
                                 std::string(to_string(DecisionScheme::kIndependent));
    const std::string* name = std::get_if<std::string>(&value);
    if (!name) wrong(expected);
    const std::optional<DecisionScheme> scheme = decision_scheme_from_string(*name);
    if (!scheme) fail(w, "expected " + expected + ", got " + quote(*name));
    field = *scheme;
  }
}

// The checks before any value: `key` names a value of the schema.
void require_key(std::string_view key, const std::string& source) {
  const Schema& sch = schema();
  if (sch.is_group(key))
    fail({source, "", -1}, quote(key) + " is a group of keys, not a value: set one of " + sch.children(key) + " under it");
  if (!sch.is_key(key)) fail_unknown({source, "", -1}, std::string(key));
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
  } catch (const sim::ParamError& e) {
    throw ScenarioError(doc.source, e.violation);
  } catch (const std::invalid_argument& e) {  // a part's own check, beyond its declaration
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

void set_text(Scenario& scenario, std::string_view key, std::string_view yaml_value, std::string_view source) {
  const std::string src(source);
  require_key(key, src);
  const Where w{src, std::string(key), -1};
  const std::string text(yaml_value);
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(w, "the value " + quote(text) + " is not valid YAML: " + e.msg);
  }
  assign(scenario, key, node, w);
}

void apply_override(Scenario& scenario, std::string_view assignment) {
  const std::string source = "--set " + clip_value(assignment);
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) fail({source, "", -1}, "expected key.path=value (no '=')");
  const std::string key = override_key(assignment);
  if (key.empty()) fail({source, "", -1}, "expected key.path=value (no key before '=')");
  set_text(scenario, key, assignment.substr(eq + 1), source);
}

Scenario resolve_scenario(const std::filesystem::path& file, std::span<const std::string> overrides) {
  return resolve_scenario(file.empty() ? Scenario{} : load_scenario_file(file), file.empty() ? "defaults" : file.string(),
                          overrides);
}

Scenario resolve_scenario(const Scenario& base, std::string_view base_name, std::span<const std::string> overrides) {
  Scenario s = base;
  for (const std::string& a : overrides) apply_override(s, a);
  // Blame the last --set of the key the error names; else all of them, since the file (or
  // the defaults) validated alone.
  const auto blame = [&](std::string_view key) {
    const std::string_view base_key = key.substr(0, key.find('['));  // task.decision_weights[1]
    std::string source;
    for (auto it = overrides.rbegin(); it != overrides.rend() && source.empty(); ++it)
      if (!base_key.empty() && override_key(*it) == base_key) source = "--set " + clip_value(*it);
    if (source.empty())
      for (const std::string& a : overrides) source += (source.empty() ? "--set " : " --set ") + clip_value(a);
    return source.empty() ? std::string(base_name) : source;
  };
  try {
    s.validate();
  } catch (const sim::ParamError& e) {
    throw ScenarioError(blame(e.violation.key), e.violation);
  } catch (const std::invalid_argument& e) {  // a part's own check, beyond its declaration
    throw ScenarioError(blame("") + ": " + e.what());
  }
  return s;
}

ScenarioValue get(const Scenario& scenario, std::string_view key, std::string_view source) {
  require_key(key, std::string(source));
  std::optional<ScenarioValue> out;
  visit_fields(scenario, [&](std::string_view name, const sim::FieldSpec&, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    if (name != key) return;
    if constexpr (std::is_same_v<T, DecisionScheme>) out = std::string(to_string(field));
    else if constexpr (std::is_same_v<T, int>) out = std::int64_t{field};
    else out = field;
  });
  return *out;
}

void set(Scenario& scenario, std::string_view key, const ScenarioValue& value, std::string_view source) {
  require_key(key, std::string(source));
  const Where w{std::string(source), std::string(key), -1};
  visit_fields(scenario, [&](std::string_view name, const sim::FieldSpec&, auto& field) {
    if (name == key) store(field, value, w);
  });
}

double get_number(const Scenario& scenario, std::string_view key, std::string_view source) {
  const ScenarioValue v = get(scenario, key, source);
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (const std::uint64_t* u = std::get_if<std::uint64_t>(&v)) return static_cast<double>(*u);
  fail({std::string(source), std::string(key), -1}, "not a number: it is " + kind_of(v));
}

std::string to_yaml(const Scenario& scenario) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::Comment("dyadsim scenario, fully resolved (struct defaults <- scenario file <- --set): every key.")
      << YAML::BeginMap;
  std::vector<std::string> open;  // the maps holding the previous key
  visit_fields(scenario, [&](std::string_view key, const sim::FieldSpec&, const auto& value) {
    std::vector<std::string> parts;  // "rig", "handle", "sector_radius"
    for (std::size_t start = 0, dot = 0; dot != std::string_view::npos; start = dot + 1) {
      dot = key.find('.', start);
      parts.emplace_back(key.substr(start, dot - start));
    }
    const std::string leaf = parts.back();
    parts.pop_back();
    std::size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common]) ++common;
    for (std::size_t d = open.size(); d > common; --d) out << YAML::EndMap;
    // A blank line before each section. The Emitter ends a line only when the next node
    // begins, so the first Newline ends the previous key's line, the second is blank.
    if (common == 0 && !parts.empty()) out << YAML::Newline << YAML::Newline;
    for (std::size_t d = common; d < parts.size(); ++d) out << YAML::Key << parts[d] << YAML::Value << YAML::BeginMap;
    out << YAML::Key << leaf << YAML::Value;
    emit(out, value);
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::array<double, 3>>)
      out << YAML::Comment("SAME, ONE, OPPO");
    open = std::move(parts);
  });
  for (std::size_t d = 0; d <= open.size(); ++d) out << YAML::EndMap;  // and the top level
  out << YAML::Newline;  // the last line's end
  return emitted(out);
}

std::vector<std::string> scenario_keys() { return schema().keys; }

std::string to_text(const ScenarioValue& value) {
  YAML::Emitter out;
  std::visit([&](const auto& v) { emit(out, v); }, value);
  return emitted(out);
}

}  // namespace dyadsim::scenarios
