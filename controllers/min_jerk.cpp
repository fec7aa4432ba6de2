#include "controllers/min_jerk.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dyadsim::controllers {

namespace {

[[noreturn]] void reject(const std::string& field, double value, const std::string& expected) {
  std::ostringstream os;
  os << field << " = " << value << ": must be " << expected;
  throw std::invalid_argument(os.str());
}

void require_finite(const std::string& field, double v) {
  if (!std::isfinite(v)) reject(field, v, "finite");
}

// The normalised reach from rest, 10 s^3 - 15 s^4 + 6 s^5, in Horner form.
double shape(double s) { return s * s * s * (10.0 + s * (-15.0 + s * 6.0)); }

}  // namespace

MinJerk::Sample MinJerk::at(double t) const {
  // After the movement: exactly at x1 (x0 + D need not round to x1).
  if (done(t)) return {x1, 0.0, 0.0};

  // Not started yet: at rest at x0.
  if (t < t0) return {x0, 0.0, 0.0};
  const double T = duration;
  const double D = x1 - x0;
  const double s = std::clamp((t - t0) / T, 0.0, 1.0);
  const double s2 = s * s;

  // Normalised shape and its s-derivatives, in Horner form:
  //   p   = 10 s^3 - 15 s^4 + 6 s^5
  //   p'  = 30 s^2 - 60 s^3 + 30 s^4
  //   p'' = 60 s - 180 s^2 + 120 s^3
  const double p = shape(s);
  const double dp = s2 * (30.0 + s * (-60.0 + s * 30.0));
  const double ddp = s * (60.0 + s * (-180.0 + s * 120.0));
  // The start velocity's term, v0 T q(s), zero at both ends with q'(0) = 1:
  //   q   = s - 6 s^3 + 8 s^4 - 3 s^5
  //   q'  = 1 - 18 s^2 + 32 s^3 - 15 s^4
  //   q'' = -36 s + 96 s^2 - 60 s^3
  const double q = s * (1.0 + s2 * (-6.0 + s * (8.0 - 3.0 * s)));
  const double dq = 1.0 + s2 * (-18.0 + s * (32.0 - 15.0 * s));
  const double ddq = s * (-36.0 + s * (96.0 - 60.0 * s));

  // Chain rule: d/dt = (1/T) d/ds.
  return {x0 + D * p + v0 * T * q, D * dp / T + v0 * dq, D * ddp / (T * T) + v0 * ddq / T};
}

double min_jerk_time_fraction(double fraction) {
  // The profile rises monotonically on [0, 1]: bisection to the double's resolution.
  if (!(fraction > 0.0)) return 0.0;
  if (fraction >= 1.0) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double s = 0.5 * (lo + hi);
    (shape(s) < fraction ? lo : hi) = s;
  }
  return 0.5 * (lo + hi);
}

MinJerk min_jerk_from(double x0, double x1, double t0, double duration, double v0) {
  require_finite("min_jerk.x0", x0);
  require_finite("min_jerk.x1", x1);
  require_finite("min_jerk.t0", t0);
  if (!(duration > 0.0)) reject("min_jerk.duration", duration, "> 0");
  require_finite("min_jerk.duration", duration);
  require_finite("min_jerk.x1 - x0", x1 - x0);
  require_finite("min_jerk.v0", v0);
  return MinJerk{x0, x1, t0, duration, v0};
}

}  // namespace dyadsim::controllers
