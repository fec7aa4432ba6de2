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
  // Returns false once the rig has diverged (see rig().diagnostics()).
  bool tick(const std::array<double, sim::kMaxHandles>& finger_force);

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
  };
  State state() const { return {rig_.state(), controller_.state(), last_}; }
  void set_state(const State& s);

 private:
  Topology topology_;
  sim::Rig rig_;
  CouplingController controller_;
  CouplingOutput last_;
};

}  // namespace dyadsim::controllers
