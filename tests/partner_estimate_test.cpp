// The partner's goal from touch (agents/partner_estimate.h): what a Kalman filter over the
// felt force must do, tested on closed forms.
#include "agents/partner_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/random.h"

namespace dyadsim::agents {
namespace {

constexpr double kDt = 0.001;  // s
constexpr double kK = 250.0;   // N/m, the subject's stiffness (and the partner's, assumed)

// Two impedances through a stiff coupling, quasi-static: the subject (kK around e) and
// the partner (k_partner around g) hold the handle where their forces cancel; the subject
// feels its own finger force kK (e − x).
struct Coupled {
  double hand, felt;
};
Coupled couple(double e, double g, double k_partner) {
  const double x = (kK * e + k_partner * g) / (kK + k_partner);
  return {x, kK * (e - x)};
}

TEST(PartnerEstimate, FindsTheGoalOfAPartnerAsStiffAsItselfWhereverItHolds) {
  for (double e : {-0.01, 0.0, 0.004}) {
    PartnerEstimate est(kK, 0.0 + 1e-6, 0.5, kDt);
    const Coupled c = couple(e, 0.012, kK);
    for (int k = 0; k < 500; ++k) est.update(c.hand, c.felt);
    EXPECT_NEAR(est.goal(), 0.012, 1e-9) << "own intent " << e;
  }
}

TEST(PartnerEstimate, AssumingItsOwnStiffnessItReadsAStifferPartnerAsAimingFurther) {
  // g_est = x − f/kK = 2x − e with x = (kK e + kp g)/(kK + kp): for e = 0, 2 kp g /(kK + kp).
  PartnerEstimate est(kK, 1e-6, 0.5, kDt);
  const double kp = 400.0, g = 0.01;
  const Coupled c = couple(0.0, g, kp);
  for (int k = 0; k < 500; ++k) est.update(c.hand, c.felt);
  EXPECT_NEAR(est.goal(), 2.0 * kp * g / (kK + kp), 1e-9);
}

TEST(PartnerEstimate, AveragesTheFeltForceNoiseDownToItsPosteriorSd) {
  // A constant goal measured with white force noise σf. The filter allows for a goal that
  // moves (its process noise), so for a still one it is conservative: the error over many
  // independent runs is at most the SD it reports (15 % margin: 400 runs), and not far
  // below it (the process noise is small against the measurement's).
  const double sigma_f = 0.08, g = 0.005;
  sim::Stream rng({.seed = 3, .purpose = sim::StreamPurpose::kTest});
  double sum2 = 0.0, reported = 0.0;
  const int runs = 400;
  for (int r = 0; r < runs; ++r) {
    PartnerEstimate est(kK, sigma_f, 0.5, kDt);
    for (int k = 0; k < 300; ++k) est.update(0.0, -kK * g + sigma_f * rng.normal());
    sum2 += std::pow(est.goal() - g, 2);
    reported = est.goal_sd();
  }
  const double measured = std::sqrt(sum2 / runs);
  EXPECT_LT(measured, 1.15 * reported);
  EXPECT_GT(measured, 0.6 * reported);
  EXPECT_LT(reported, 0.3 * sigma_f / kK);  // far better than one measurement
}

TEST(PartnerEstimate, TracksAPartnerThatMovesAtConstantSpeedWithItsSpeed) {
  // A goal moving at 50 mm/s: after settling, the velocity state carries it without lag.
  PartnerEstimate est(kK, 1e-3, 0.5, kDt);
  double g = 0.0;
  for (int k = 0; k < 2000; ++k) {
    g += 0.05 * kDt;
    est.update(0.0, -kK * g);
  }
  EXPECT_NEAR(est.goal_velocity(), 0.05, 1e-3);
  EXPECT_NEAR(est.goal(), g, 1e-5);
}

}  // namespace
}  // namespace dyadsim::agents
