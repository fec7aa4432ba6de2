#include "agents/human_perception.h"

#include <cmath>

#include "agents/human.h"

namespace dyadsim::agents {

HumanPerception::HumanPerception(const HumanTraits& traits, double x_max, double dt)
    : haptic_delay_(traits.haptic_delay),
      activation_tau_(traits.activation_tau),
      force_acuity_(traits.force_acuity),
      seen_cursor_(traits.visual_delay, dt),
      seen_cursor_before_(traits.visual_delay + kMotionWindow, dt),
      felt_force_(traits.haptic_delay, dt),
      felt_hand_(traits.haptic_delay, dt),
      // The partner is assumed to reach like the subject itself: the goal's acceleration
      // is of the order of the peak of a minimum-jerk reach over X_MAX in its own
      // movement time, 10/√3 · X_MAX / T².
      partner_(traits.stiffness, traits.force_acuity,
               10.0 / std::sqrt(3.0) * x_max / (traits.movement_time * traits.movement_time), dt) {}

HumanPerception::Percept HumanPerception::sense(const Observation& obs, bool told_alone, sim::Stream& rng) {
  Percept p;
  p.cursor = seen_cursor_.push(obs.cursor);
  p.cursor_before = seen_cursor_before_.push(obs.cursor);
  p.felt_force = felt_force_.push(obs.handle_force + force_acuity_ * rng.normal());
  const double felt_hand = felt_hand_.push(obs.hand_position);
  if (!told_alone) partner_.update(felt_hand, p.felt_force);
  return p;
}

// The estimate is of the partner's goal a haptic delay ago; the subject's command takes an
// activation time to act. A forward model bridges both (Miall & Wolpert 1996): the goal
// extrapolated by its estimated velocity over the subject's own delays.
double HumanPerception::partner_goal_now() const {
  return partner_.goal() + partner_.goal_velocity() * (haptic_delay_ + activation_tau_);
}

}  // namespace dyadsim::agents
