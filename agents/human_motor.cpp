#include "agents/human_motor.h"

#include <algorithm>
#include <cmath>

#include "agents/human.h"

namespace dyadsim::agents {

namespace {
constexpr double kCorrectionLeak = 1.0;  // 1/s: the visual correction forgets slowly
constexpr double kWanderTime = 0.3;      // s: correlation time of the intent's wander
}  // namespace

HumanMotor::HumanMotor(const HumanTraits& t, double dt)
    : dt_(dt),
      stiffness_(t.stiffness),
      damping_(t.damping),
      force_limit_(t.force_limit),
      noise_fraction_(t.noise_fraction),
      noise_floor_(t.noise_floor),
      feedback_gain_(t.feedback_gain),
      wander_decay_(std::exp(-dt / kWanderTime)),
      wander_gain_(t.intent_noise * std::sqrt(1.0 - wander_decay_ * wander_decay_)),
      activation_step_(1.0 - std::exp(-dt / t.activation_tau)) {}

// A hand already pushing with all its force toward the error does not add to its intended
// displacement (conditional integration, the usual anti-windup): otherwise a subject held
// on the wrong branch of a conflict winds its correction up by centimetres, and after the
// choice pushes at its limit against its partner for seconds.
void HumanMotor::correct(double target, double seen_cursor) {
  const double step = feedback_gain_ * (target - seen_cursor);
  const bool winds_up = (step > 0.0 && saturated_ > 0) || (step < 0.0 && saturated_ < 0);
  correction_ += dt_ * ((winds_up ? 0.0 : step) - kCorrectionLeak * correction_);
}

double HumanMotor::act(double aim, double hand_position, double hand_velocity, sim::Stream& rng) {
  // Exact discretization of an Ornstein-Uhlenbeck wander of SD intent_noise.
  wander_ = wander_decay_ * wander_ + wander_gain_ * rng.normal();
  intent_ = aim + correction_ + wander_;
  equilibrium_ += activation_step_ * (intent_ - equilibrium_);
  const double elastic = stiffness_ * (equilibrium_ - hand_position);
  saturated_ = elastic > force_limit_ ? 1 : elastic < -force_limit_ ? -1 : 0;
  double f = std::clamp(elastic, -force_limit_, force_limit_);
  f += (noise_floor_ + noise_fraction_ * std::abs(f)) * rng.normal();
  return f - damping_ * hand_velocity;
}

}  // namespace dyadsim::agents
