// What a synthetic subject perceives, and when (agents/human.h is the whole subject).
//
//  - Vision: the cursor through the visual delay (80-150 ms in the literature), and the same
//    a short window earlier, to judge whether it is coming its way.
//  - Touch: the force on the finger with the noise of force perception (force_acuity) and
//    the hand's own position, both through the haptic delay (≈ 50 ms); from them, the
//    partner's goal (partner_estimate.h; Takagi et al. 2017).
// The screen (path ahead, highlight) needs no delay model: the path is drawn ahead of the
// cursor, so what matters is when the subject reads it, which the decision decides.
#pragma once

#include "agents/agent.h"
#include "agents/delay_line.h"
#include "agents/partner_estimate.h"
#include "sim/random.h"

namespace dyadsim::agents {

struct HumanTraits;

class HumanPerception {
 public:
  // Under conflict, "the cursor comes its way" is judged on the seen cursor's motion over
  // this window (s).
  static constexpr double kMotionWindow = 0.05;

  HumanPerception(const HumanTraits& traits, double x_max, double dt);

  struct Percept {
    double cursor = 0.0;         // m, the cursor as seen now (a visual delay ago)
    double cursor_before = 0.0;  // m, the same, kMotionWindow earlier
    double felt_force = 0.0;     // N, its finger force as felt now (a haptic delay ago), noisy
  };
  // One tick: pushes the observation through the delays (one noise draw from rng for the
  // felt force) and, unless the subject knows it is alone, updates the partner's goal.
  Percept sense(const Observation& obs, bool told_alone, sim::Stream& rng);

  // The partner's goal as felt (a haptic delay ago), m.
  double partner_goal_felt() const { return partner_.goal(); }
  double partner_goal_sd() const { return partner_.goal_sd(); }  // m, its posterior SD
  // The same carried forward over the subject's own delays, where it drives the hand.
  double partner_goal_now() const;

 private:
  double haptic_delay_, activation_tau_, force_acuity_;
  DelayLine seen_cursor_, seen_cursor_before_, felt_force_, felt_hand_;
  PartnerEstimate partner_;
};

}  // namespace dyadsim::agents
