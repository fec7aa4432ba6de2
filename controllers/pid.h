// Discrete-time PID for the 1 kHz control loop.
//
// The controller is input -> output: the caller supplies the error and its rate (from a
// velocity estimate, so the D term never differentiates encoder quantization), and a
// fixed, explicit dt. The only thing carried between ticks is the integral, exposed as
// State for snapshots.
//
// Anti-windup is twofold. The integral term is clamped to +-integral_limit, and
// integration is conditional: when the output is saturated and this tick's increment
// would push it deeper into saturation, the integral is held. A long saturated period
// therefore leaves no stored charge, and the output leaves saturation as soon as the
// error changes sign.
#pragma once

#include <limits>
#include <string>

#include "sim/field.h"

namespace dyadsim::controllers {

struct PidGains {
  double kp = 0.0;  // N/m (or output unit per error unit)
  double ki = 0.0;  // N/(m·s) (output unit per error unit·s)
  double kd = 0.0;  // N·s/m (output unit per error unit/s)
  // Clamp on |ki * integral| (anti-windup). Default: no clamp.
  double integral_limit = std::numeric_limits<double>::infinity();  // output units
  // Clamp on |output|. Default: no clamp.
  double output_limit = std::numeric_limits<double>::infinity();  // output units

  // Checks the ranges of visit_fields, keys under prefix: validate("coupling.pid") on
  // kp = -1 throws sim::ParamError {coupling.pid.kp, -1, in [0, inf) N/m}. NaN is rejected
  // everywhere; infinity only for the two limits.
  void validate(const std::string& prefix) const;
};

// The gains as the coupling uses them (units of a position-to-force PID).
template <sim::params_of<PidGains> P, class V>
void visit_fields(P& p, V&& v) {
  constexpr std::string_view kTuned = "ours: tuned with dyadsim probe on the default rig (docs/rig.md)";
  v("kp", {"N/m", sim::Range::at_least(0.0), kTuned}, p.kp);
  v("ki", {"N/(m·s)", sim::Range::at_least(0.0), kTuned}, p.ki);
  v("kd", {"N·s/m", sim::Range::at_least(0.0), kTuned}, p.kd);
  v("integral_limit", {"N", sim::Range::closed(0.0, sim::kInf), kTuned}, p.integral_limit);
  v("output_limit", {"N", sim::Range::left_open(0.0, sim::kInf), "ours: about the motor's maximum at the tip"},
    p.output_limit);
}

class Pid {
 public:
  // Validates the gains (prefix "pid"); throws std::invalid_argument on bad gains.
  explicit Pid(const PidGains& g);

  // error = setpoint - measurement; error_rate its time derivative, supplied by the
  // caller; dt > 0 in s (not checked: the step loop never throws). Returns the saturated
  // output kp*e + ki*integral + kd*de/dt, clamped to +-output_limit. The integral includes
  // this tick's ki*e*dt (unless held by anti-windup). Non-finite input propagates to the
  // output and the state, for the caller's diagnostics to report.
  double update(double error, double error_rate, double dt);
  // Forgets the integral.
  void reset();
  // Current ki*integral contribution, output units, |.| <= integral_limit.
  double integral_term() const { return state_.integral; }

  const PidGains& gains() const { return gains_; }

  // State for snapshots: exactly what update() carries between calls.
  struct State {
    // Accumulated sum of ki*e*dt (already weighted by ki), output units,
    // |.| <= integral_limit.
    double integral = 0.0;
  };
  State state() const { return state_; }
  void set_state(const State& s) { state_ = s; }

 private:
  PidGains gains_;
  State state_{};
};

}  // namespace dyadsim::controllers
