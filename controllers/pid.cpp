#include "controllers/pid.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dyadsim::controllers {

namespace {

[[noreturn]] void reject(const std::string& field, double value, const std::string& expected) {
  std::ostringstream os;
  os << field << " = " << value << ": must be " << expected;
  throw std::invalid_argument(os.str());
}

// A gain: finite and >= 0. NaN fails the first comparison.
void require_gain(const std::string& field, double v) {
  if (!(v >= 0.0)) reject(field, v, ">= 0");
  if (!std::isfinite(v)) reject(field, v, "finite");
}

}  // namespace

void PidGains::validate(const std::string& prefix) const {
  const std::string p = prefix + ".";
  require_gain(p + "kp", kp);
  require_gain(p + "ki", ki);
  require_gain(p + "kd", kd);
  // Limits may be +infinity ("no clamp"); NaN fails both comparisons.
  if (!(integral_limit >= 0.0)) reject(p + "integral_limit", integral_limit, ">= 0");
  if (!(output_limit > 0.0)) reject(p + "output_limit", output_limit, "> 0");
}

Pid::Pid(const PidGains& g) : gains_(g) { gains_.validate("pid"); }

double Pid::update(double error, double error_rate, double dt) {
  const double p = gains_.kp * error;
  const double d = gains_.kd * error_rate;

  // Candidate integral: this tick's increment, clamped to the integral limit.
  const double held = state_.integral;
  const double next = std::clamp(held + gains_.ki * error * dt, -gains_.integral_limit,
                                 gains_.integral_limit);

  // Conditional integration: if the output would be saturated and the increment points
  // the same way as the output, integrating further only stores charge that must later
  // be unwound. Integrate only up to the point where the output meets the limit (never
  // backwards past the held value). Refusing the whole increment instead would leave the
  // output stalled just short of the limit for as long as the error persists. An
  // increment that pulls the output back toward the linear range is always accepted.
  const double u_next = p + next + d;
  const bool deeper = std::abs(u_next) > gains_.output_limit && (next - held) * u_next > 0.0;
  if (deeper) {
    const double to_limit = std::copysign(gains_.output_limit, u_next) - p - d;
    state_.integral = std::clamp(to_limit, std::min(held, next), std::max(held, next));
  } else {
    state_.integral = next;
  }

  return std::clamp(p + state_.integral + d, -gains_.output_limit, gains_.output_limit);
}

void Pid::reset() { state_ = State{}; }

}  // namespace dyadsim::controllers
