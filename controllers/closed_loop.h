// The rig under its 1 kHz controller: what the paper's Xenomai loop did. Each tick the
// controller reads the sensors sampled at the end of the previous tick, computes motor
// torques and object forces, and the rig integrates them, held, over the tick.
// Agents (people, robots) act through finger forces at the handle tips.
#pragma once

#include <array>

#include "controllers/condition.h"
#include "controllers/coupling.h"
#include "sim/rig.h"

namespace dyadsim::controllers {

struct ControlParams {
  CouplingParams coupling;
  void validate() const { coupling.validate(); }
};

class ClosedLoop {
 public:
  ClosedLoop(const sim::RigParams& rig, const ControlParams& control, Condition condition,
             sim::StreamKey noise_key);

  // One control tick with the given finger force (N) at each handle tip.
  // Returns false once the rig has diverged (see diagnostics()).
  bool tick(const std::array<double, sim::kMaxHandles>& finger_force);

  // The rig's diagnostics, with saturated_ticks counting every tick in which a motor sat
  // at its limit (the controller's clamp or the rig's stall torque), and `saturated` set
  // if that is more than rig.saturation_limit of the ticks so far (unless it diverged).
  sim::Diagnostics diagnostics() const;

  const sim::Rig& rig() const { return rig_; }
  sim::Rig& rig() { return rig_; }
  const Topology& topology() const { return topology_; }
  const CouplingController& controller() const { return controller_; }
  // The last tick's controller output (coupling forces, motor torques, object forces).
  const CouplingOutput& last_output() const { return last_; }
  double time() const { return rig_.time(); }

  // The cursor on the screen of whoever holds handle h: the position of its object.
  double cursor(int h) const { return rig_.object(object_of(h)).position; }
  double cursor_velocity(int h) const { return rig_.object(object_of(h)).velocity; }
  int object_of(int h) const { return topology_.groups[topology_.group_of_handle[h]].object; }

  struct State {
    sim::RigState rig;
    CouplingController::State controller;
    CouplingOutput last;
    std::int64_t saturated_ticks = 0;
  };
  State state() const { return {rig_.state(), controller_.state(), last_, saturated_ticks_}; }
  void set_state(const State& s);

 private:
  Topology topology_;
  sim::Rig rig_;
  CouplingController controller_;
  CouplingOutput last_;
  std::int64_t saturated_ticks_ = 0;
};

}  // namespace dyadsim::controllers
