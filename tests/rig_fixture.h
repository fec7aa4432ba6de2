// Small helpers shared by the rig and controller tests.
#pragma once

#include <cstring>
#include <vector>

#include "sim/rig.h"

namespace dyadsim::test {

// A rig without losses: the physical properties are then exact predictions.
inline sim::RigParams lossless_rig() {
  sim::RigParams p;
  p.handle.coulomb_friction = 0.0;
  p.handle.viscous_friction = 0.0;
  p.handle.cable_damping = 0.0;
  p.handle.force_noise_sd = 0.0;
  return p;
}

// The bits of every double of the rig's state, to compare runs exactly.
inline std::vector<unsigned char> state_bytes(const sim::RigState& s) {
  std::vector<unsigned char> out;
  auto add = [&](const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    out.insert(out.end(), c, c + n);
  };
  for (const auto& h : s.handles) {
    for (double v : {h.motor_angle, h.sector_angle, h.motor_velocity, h.sector_velocity,
                     h.force_filtered, h.sensors.force, h.applied_torque, h.finger_force})
      add(&v, sizeof v);
    add(&h.sensors.encoder_counts, sizeof h.sensors.encoder_counts);
  }
  for (const auto& o : s.objects) {
    add(&o.position, sizeof o.position);
    add(&o.velocity, sizeof o.velocity);
  }
  add(&s.tick, sizeof s.tick);
  return out;
}

// A deterministic, varied input for tick k: torques and forces of a few frequencies.
inline sim::RigInput wobbly_input(std::int64_t k) {
  sim::RigInput in;
  const double t = 1e-3 * static_cast<double>(k);
  for (int h = 0; h < sim::kMaxHandles; ++h) {
    in.motor_torque[h] = 0.004 * std::sin(7.0 * t + h);
    in.finger_force[h] = 0.8 * std::sin(3.0 * t + 0.5 * h) + 0.3 * std::sin(41.0 * t);
  }
  for (int o = 0; o < sim::kMaxObjects; ++o) in.object_force[o] = 0.2 * std::cos(5.0 * t + o);
  return in;
}

}  // namespace dyadsim::test
