// One declaration per parameter, in the way of Drake's Serialize/Visit: each params struct
// has, next to it, a visit_fields(p, v) that calls v(name, FieldSpec, field) once per field,
// in the order the YAML shows them. The scenario schema (scenarios/scenario.h), validation,
// YAML load and emit, --set, `dyadsim scenario --keys`/--markdown, docs/scenario.md and the
// round-trip tests all read these declarations; adding a parameter is one v(...) line.
#pragma once

#include <array>
#include <concepts>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace dyadsim::sim {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// An interval, either end open. A value is in it if it compares inside: NaN never is, and
// an infinite value only at a closed infinite end ([0, inf]: the PID's "no clamp").
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = true, hi_open = true;

  static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }      // [lo, hi]
  static constexpr Range left_open(double lo, double hi) { return {lo, hi, true, false}; }    // (lo, hi]
  static constexpr Range right_open(double lo, double hi) { return {lo, hi, false, true}; }   // [lo, hi)
  static constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }          // (lo, hi)
  static constexpr Range at_least(double lo) { return {lo, kInf, false, true}; }              // [lo, inf)
  static constexpr Range above(double lo) { return {lo, kInf, true, true}; }                  // (lo, inf)
  static constexpr Range any() { return {}; }                                                  // finite

  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string text() const;  // "[0.01, 0.5]", "(0, inf)"
};

// What a field is: its unit, the values it takes and where its value comes from.
struct FieldSpec {
  std::string_view unit;    // SI; "" for a count, a fraction, a flag or a name
  Range range;              // each element of a list; a flag or a name has none
  std::string_view source;  // "paper: ...", a citation, "fitted from ...", "ours: reason"
  std::string_view also = {};  // a rule across fields that validate() checks, e.g. "< rig.handle.sector_radius"
};

// A value that breaks its rule, typed: messages are formatted from it, never parsed.
struct Violation {
  std::string key;    // full key path, e.g. "rig.handle.sector_radius"
  std::string value;  // as the scenario writes it (format_number)
  std::string rule;   // what it must be, e.g. "in [0.001, 0.5] m"
  std::string text() const { return key + " = " + value + ": must be " + rule; }
};
struct ParamError : std::invalid_argument {
  explicit ParamError(Violation v) : std::invalid_argument(v.text()), violation(std::move(v)) {}
  Violation violation;
};
[[noreturn]] void reject(std::string key, double value, std::string rule);
[[noreturn]] void reject(std::string key, int value, std::string rule);

// Shortest decimal form that reads back to the same double; YAML's .inf, -.inf, .nan.
std::string format_number(double v);

// "in [0.01, 0.5] m": the rule a range and unit state.
std::string range_rule(const FieldSpec& f);

template <class P, class T>
concept params_of = std::same_as<std::remove_const_t<P>, T>;

// Calls v(prefix + name, spec, field) for a visitor that gives names under `prefix`.
template <class V>
struct Prefixed {
  std::string_view prefix;
  V& v;
  template <class F>
  void operator()(std::string_view name, const FieldSpec& spec, F& field) const {
    v(std::string(prefix) + std::string(name), spec, field);
  }
};
template <class V>
Prefixed(std::string_view, V&) -> Prefixed<V>;

// Checks one value against its declaration; numbers only (flags, names and the seed take
// any value their type holds). Throws ParamError naming `key`.
template <class T>
void check_field(std::string_view key, const FieldSpec& f, const T& value) {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int>) {
    if (!f.range.contains(static_cast<double>(value))) reject(std::string(key), value, range_rule(f));
  } else if constexpr (std::is_same_v<T, std::array<double, 3>>) {
    for (std::size_t i = 0; i < value.size(); ++i)
      if (!f.range.contains(value[i]))
        reject(std::string(key) + "[" + std::to_string(i) + "]", value[i], range_rule(f));
  }
}

// Every field of `p` against its declared range, keys prefixed with `prefix` ("rig.").
template <class P>
void check_fields(const P& p, std::string_view prefix) {
  visit_fields(p, [&](std::string_view name, const FieldSpec& f, const auto& value) {
    check_field(std::string(prefix) + std::string(name), f, value);
  });
}

}  // namespace dyadsim::sim
