// Velocity from a sampled position, e.g. a quantized encoder.
//
// A backward difference (x_k - x_{k-1}) / dt is exact for a ramp but turns each encoder
// count into a velocity spike of one count per dt (19 µm at 1 kHz is 19 mm/s). A
// first-order low-pass follows it, discretised exactly for a signal held over each
// sample:
//   v_k = v_{k-1} + alpha (raw_k - v_{k-1}),  alpha = 1 - exp(-2π f_c dt),
// so a step in raw velocity gives 1 - exp(-2π f_c t) at the sample times. The trade-off
// is lag: a lower cutoff smooths quantization but delays the estimate by ≈ 1/(2π f_c).
//
// The first update after construction or reset() has no previous position: it primes
// the estimator and returns 0.
#pragma once

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/field.h"

namespace dyadsim::controllers {

struct VelocityEstimatorParams {
  // Low-pass cutoff. The upper bound depends on the loop period and is checked by the
  // VelocityEstimator constructor.
  double cutoff_hz = 200.0;

  // Checks the range of visit_fields, keys under prefix; throws sim::ParamError, e.g.
  // {coupling.velocity.cutoff_hz, 0, in (0, inf) Hz}. NaN and infinity rejected.
  void validate(const std::string& prefix) const { sim::check_fields(*this, prefix + "."); }
};

template <sim::params_of<VelocityEstimatorParams> P, class V>
void visit_fields(P& p, V&& v) {
  v("cutoff_hz", {"Hz", sim::Range::above(0.0), "ours: smooths the 19 µm encoder counts, ≈ 0.8 ms lag",
                  "<= 1/(2 rig.control_dt)"},
    p.cutoff_hz);
}

class VelocityEstimator {
 public:
  // dt: sample period, s, finite, > 0. Throws std::invalid_argument on bad params, a bad
  // dt, or a cutoff above the Nyquist frequency 1/(2 dt).
  VelocityEstimator(const VelocityEstimatorParams& params, double dt) : dt_(dt) {
    params.validate("velocity_estimator");
    if (!(std::isfinite(dt) && dt > 0.0)) {
      std::ostringstream os;
      os << "velocity_estimator dt = " << dt << ": must be finite and > 0";
      throw std::invalid_argument(os.str());
    }
    const double nyquist_hz = 0.5 / dt;
    if (!(params.cutoff_hz <= nyquist_hz)) {
      std::ostringstream os;
      os << "velocity_estimator.cutoff_hz = " << params.cutoff_hz
         << ": must be <= 1/(2 dt) = " << nyquist_hz << " Hz";
      throw std::invalid_argument(os.str());
    }
    alpha_ = 1.0 - std::exp(-2.0 * std::numbers::pi * params.cutoff_hz * dt);
  }

  // Feeds one position sample (m) and returns the filtered velocity (m/s).
  double update(double position) {
    if (!state_.primed) {
      // No previous sample: start from rest here.
      state_ = State{position, 0.0, true};
      return 0.0;
    }
    const double raw = (position - state_.last_position) / dt_;
    state_.velocity += alpha_ * (raw - state_.velocity);
    state_.last_position = position;
    return state_.velocity;
  }

  // Latest estimate, m/s.
  double velocity() const { return state_.velocity; }

  // Forgets the past: velocity 0, and the next update primes again (and returns 0).
  // position (m) is recorded as last_position so that state() reads sensibly meanwhile.
  void reset(double position) { state_ = State{position, 0.0, false}; }

  // Filter gain per sample, in (0, 1).
  double alpha() const { return alpha_; }

  // State for snapshots: exactly what update() carries between calls.
  struct State {
    double last_position = 0.0;  // m. Previous sample (meaningful once primed).
    double velocity = 0.0;       // m/s. Filter output.
    bool primed = false;         // true once a previous sample exists
  };
  State state() const { return state_; }
  void set_state(const State& s) { state_ = s; }

 private:
  double dt_;           // s, > 0
  double alpha_ = 0.0;  // 1 - exp(-2π f_c dt)
  State state_{};
};

}  // namespace dyadsim::controllers
