// The robot partner's low-level controller: a finger that behaves as a spring-damper
// around a desired position and velocity,
//   F = k (x_d − x) + b (v_d − v).
// Pure input → output: no state, so nothing to snapshot. With the default rig (handle of
// effective mass ≈ 14 g coupled by a 3000 N/m PID to a 40 g object, at 1 kHz) the robot's
// gains of docs/robot.md stay far inside the discrete-time stability region.
#pragma once

namespace dyadsim::controllers {

struct ImpedanceGains {
  double stiffness = 0.0;  // N/m, ≥ 0
  double damping = 0.0;    // N·s/m, ≥ 0
};

// The force (N, + = rightward) the impedance applies at the handle tip.
inline double impedance_force(const ImpedanceGains& g, double x_desired, double v_desired, double x,
                              double v) {
  return g.stiffness * (x_desired - x) + g.damping * (v_desired - v);
}

}  // namespace dyadsim::controllers
