// Minimum-jerk point-to-point trajectory (Flash & Hogan 1985).
//
// The smooth reach that minimises the integral of squared jerk between two rest states:
//   x(t) = x0 + D (10 s^3 - 15 s^4 + 6 s^5),  s = (t - t0) / T clamped to [0, 1],  D = x1 - x0.
// Position, velocity and acceleration are all continuous at both ends, where velocity and
// acceleration are zero; velocity peaks at 1.875 D / T at mid-time. Time is explicit:
// at() is a pure function of t, so the trajectory carries no state to snapshot.
#pragma once

namespace dyadsim::controllers {

struct MinJerk {
  double x0 = 0.0;        // m, finite. Start position.
  double x1 = 0.0;        // m, finite. End position.
  double t0 = 0.0;        // s, finite. Start time.
  double duration = 1.0;  // s, finite, > 0. Movement time T.

  struct Sample {
    double position;      // m
    double velocity;      // m/s
    double acceleration;  // m/s²
  };

  // Before t0: at rest at x0. From t0 + T on: at rest at exactly x1.
  Sample at(double t) const;
  // True from t0 + T on.
  bool done(double t) const { return t >= t0 + duration; }
  // Signed peak velocity 1.875 D / T, reached at t0 + T/2, m/s.
  double peak_velocity() const { return 1.875 * (x1 - x0) / duration; }
};

// Builds a validated trajectory. Throws std::invalid_argument naming the field and the
// bad value on non-finite input (x0, x1, t0, duration, or x1 - x0 overflowing) or
// duration <= 0, e.g. "min_jerk.duration = 0: must be > 0".
MinJerk min_jerk_from(double x0, double x1, double t0, double duration);

}  // namespace dyadsim::controllers
