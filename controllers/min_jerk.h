// Minimum-jerk point-to-point trajectory (Flash & Hogan 1985).
//
// The smooth reach that minimises the integral of squared jerk between two rest states:
//   x(t) = x0 + D (10 s^3 - 15 s^4 + 6 s^5),  s = (t - t0) / T clamped to [0, 1],  D = x1 - x0.
// Position, velocity and acceleration are all continuous at both ends, where velocity and
// acceleration are zero; velocity peaks at 1.875 D / T at mid-time.
// A reach may also start in motion, with velocity v0 (and no acceleration), as when a
// person joins a movement already under way: the minimum-jerk quintic for those end
// conditions adds v0 T (s - 6 s^3 + 8 s^4 - 3 s^5), and it still ends at rest on x1. With
// v0 = 0 it is the classic reach, bit for bit. Time is explicit: at() is a pure function
// of t, so the trajectory carries no state to snapshot. The robot partner and the synthetic
// humans reach with this one implementation.
#pragma once

namespace dyadsim::controllers {

struct MinJerk {
  double x0 = 0.0;        // m, finite. Start position.
  double x1 = 0.0;        // m, finite. End position.
  double t0 = 0.0;        // s, finite. Start time.
  double duration = 1.0;  // s, finite, > 0. Movement time T.
  double v0 = 0.0;        // m/s, finite. Velocity at t0 (0: a reach from rest).

  struct Sample {
    double position;      // m
    double velocity;      // m/s
    double acceleration;  // m/s²
  };

  // Before t0: at rest at x0. From t0 + T on: at rest at exactly x1.
  Sample at(double t) const;
  // True from t0 + T on.
  bool done(double t) const { return t >= t0 + duration; }
  // Signed peak velocity 1.875 D / T of a reach from rest, reached at t0 + T/2, m/s.
  double peak_velocity() const { return 1.875 * (x1 - x0) / duration; }
};

// The fraction of its movement time after which a reach from rest has covered `fraction`
// of its distance: the inverse of 10 s^3 - 15 s^4 + 6 s^5 (0.5 at 0.5; 0.3 at 0.39).
// 0 for fraction <= 0 (or NaN), 1 for fraction >= 1.
double min_jerk_time_fraction(double fraction);

// Builds a validated trajectory. Throws std::invalid_argument naming the field and the
// bad value on non-finite input (x0, x1, t0, duration, v0, or x1 - x0 overflowing) or
// duration <= 0, e.g. "min_jerk.duration = 0: must be > 0".
MinJerk min_jerk_from(double x0, double x1, double t0, double duration, double v0 = 0.0);

}  // namespace dyadsim::controllers
