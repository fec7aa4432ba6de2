#include "sim/field.h"

#include <charconv>
#include <cmath>

namespace dyadsim::sim {

std::string format_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

namespace {
std::string bound(double v) { return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : format_number(v); }
}  // namespace

std::string Range::text() const {
  return std::string(lo_open ? "(" : "[") + bound(lo) + ", " + bound(hi) + (hi_open ? ")" : "]");
}

std::string range_rule(const FieldSpec& f) {
  return "in " + f.range.text() + (f.unit.empty() ? "" : " " + std::string(f.unit));
}

void reject(std::string key, double value, std::string rule) {
  throw ParamError({std::move(key), format_number(value), std::move(rule)});
}
void reject(std::string key, int value, std::string rule) {
  throw ParamError({std::move(key), std::to_string(value), std::move(rule)});
}

}  // namespace dyadsim::sim
