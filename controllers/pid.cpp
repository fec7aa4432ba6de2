#include "controllers/pid.h"

#include <algorithm>
#include <cmath>

namespace dyadsim::controllers {

void PidGains::validate(const std::string& prefix) const { sim::check_fields(*this, prefix + "."); }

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
