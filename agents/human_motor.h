// How a synthetic subject's hand acts (agents/human.h is the whole subject).
//
// An equilibrium-point model. The intended position (the neural command) passes through
// first-order muscle activation (activation_tau, ≈ 40 ms); the hand's impedance (stiffness,
// damping) acts on the actual handle without that lag (a lagged impedance was measured to
// be unstable). The elastic force is capped at force_limit. Motor noise is
// signal-dependent, noise_floor + noise_fraction·|F| (Harris & Wolpert 1998). The intent
// also wanders slowly (intent_noise, an Ornstein-Uhlenbeck process of 0.3 s correlation),
// and a slow integral of the seen tracking error (feedback_gain) corrects it; it does not
// integrate further while the hand already pushes at its force limit toward the error.
#pragma once

#include "sim/random.h"

namespace dyadsim::agents {

struct HumanTraits;

class HumanMotor {
 public:
  explicit HumanMotor(const HumanTraits& traits, double dt);

  // The visual correction: integrates the seen error (target − seen cursor, m) this tick.
  void correct(double target, double seen_cursor);
  // The finger force (N) for this tick, aiming at `aim` (m, before correction and wander),
  // with the hand at (position, velocity). Two draws from rng: the wander, the motor noise.
  double act(double aim, double hand_position, double hand_velocity, sim::Stream& rng);

  double intent() const { return intent_; }  // m, last tick's intended position

 private:
  double dt_, stiffness_, damping_, force_limit_, noise_fraction_, noise_floor_, feedback_gain_;
  // Per-tick constants of the two first-order processes (exact discretizations over dt).
  double wander_decay_;     // exp(−dt / 0.3 s)
  double wander_gain_;      // m, intent_noise · √(1 − decay²): the wander keeps SD intent_noise
  double activation_step_;  // 1 − exp(−dt / activation_tau)
  double correction_ = 0.0;   // m, integrated visual correction
  double intent_ = 0.0;       // m, the intended position (the neural command), last tick
  double equilibrium_ = 0.0;  // m, the activated intent: the hand's equilibrium point
  double wander_ = 0.0;       // m, intent noise (Ornstein-Uhlenbeck)
  int saturated_ = 0;         // last tick's elastic force at +force_limit (1), −force_limit (−1), or not (0)
};

}  // namespace dyadsim::agents
