// Properties of the velocity estimator: exact on a ramp in steady state, the filter's
// step response is the continuous first-order one at the sample times, and encoder
// quantization averages out.
#include "controllers/velocity_estimator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dyadsim::controllers {
namespace {

constexpr double kDt = 0.001;  // s: the 1 kHz control loop
// Backward difference of positions ~0.1 m over 1 ms: rounding ≈ eps·0.1/1e-3 ≈ 2e-14 m/s,
// accumulated over at most a few thousand filter steps.
constexpr double kRampTol = 1e-9;  // m/s
constexpr double kStepTol = 1e-10;  // m/s
// Ticks after which the start-up transient (1 - alpha)^n is below 1e-20 for any cutoff
// used here (alpha >= 0.118 at 20 Hz).
constexpr int kSettleTicks = 400;
// Encoder resolution at the handle tip (2000 counts/rev on the HapKit transmission).
constexpr double kQuantum = 19e-6;  // m
constexpr int kWindowTicks = 2000;   // averaging window for the quantized ramp
// Bound on |mean estimate - slope| over the window, from summing the filter recursion:
// mean(raw) is within q/(N dt) of the slope (q/2 rounding at each end), and the filter's
// mean differs from mean(raw) by |y_end - y_start| / (alpha N) <= (q/dt) / (alpha N).
// alpha >= 0.5 at the 200 Hz default (it is 0.715).
constexpr double kMinAlpha = 0.5;
constexpr double kQuantizedMeanTol = kQuantum / (kWindowTicks * kDt) * (1.0 + 1.0 / kMinAlpha);

VelocityEstimator make(double cutoff_hz) {
  VelocityEstimatorParams p;
  p.cutoff_hz = cutoff_hz;
  return VelocityEstimator(p, kDt);
}

double quantize(double x) { return kQuantum * std::round(x / kQuantum); }

TEST(VelocityEstimator, FirstUpdatePrimesAndReturnsZero) {
  VelocityEstimator est = make(200.0);
  EXPECT_FALSE(est.state().primed);
  EXPECT_EQ(est.update(0.25), 0.0);
  EXPECT_EQ(est.velocity(), 0.0);
  EXPECT_TRUE(est.state().primed);
  EXPECT_EQ(est.state().last_position, 0.25);
  // A held position reads as rest.
  EXPECT_EQ(est.update(0.25), 0.0);
}

TEST(VelocityEstimator, ResetForgetsThePast) {
  VelocityEstimator est = make(200.0);
  for (int k = 0; k < 50; ++k) est.update(0.1 * k * kDt);
  ASSERT_GT(est.velocity(), 0.0);
  est.reset(0.7);
  EXPECT_EQ(est.velocity(), 0.0);
  EXPECT_FALSE(est.state().primed);
  // The jump from 0.005 to 0.9 is not read as a velocity: the first update re-primes.
  EXPECT_EQ(est.update(0.9), 0.0);
  EXPECT_EQ(est.update(0.9), 0.0);
}

TEST(VelocityEstimator, RampGivesSlopeInSteadyState) {
  for (double cutoff : {20.0, 200.0, 500.0}) {
    for (double slope : {0.15, -0.03}) {
      VelocityEstimator est = make(cutoff);
      const double x0 = 0.03;
      double v = 0.0;
      for (int k = 0; k <= kSettleTicks; ++k) v = est.update(x0 + slope * k * kDt);
      EXPECT_NEAR(v, slope, kRampTol) << "cutoff " << cutoff << " Hz, slope " << slope;
    }
  }
}

TEST(VelocityEstimator, StepResponseMatchesContinuousFirstOrder) {
  // Positions x_k = x0 + V k dt make the raw difference a step of height V at the first
  // non-priming update; after n updates the estimate should be V (1 - exp(-2π f_c n dt)).
  const double V = 0.1, x0 = 0.01;
  for (double cutoff : {20.0, 200.0, 500.0}) {
    VelocityEstimator est = make(cutoff);
    ASSERT_EQ(est.update(x0), 0.0);
    for (int n = 1; n <= 100; ++n) {
      const double v = est.update(x0 + V * n * kDt);
      const double expected = V * (1.0 - std::exp(-2.0 * std::numbers::pi * cutoff * n * kDt));
      ASSERT_NEAR(v, expected, kStepTol) << "cutoff " << cutoff << " Hz, n = " << n;
    }
  }
}

TEST(VelocityEstimator, QuantizedRampAveragesToSlope) {
  // 53.7 µm per tick: 2.83 counts, so the raw difference toggles between 2 and 3 counts.
  const double slope = 0.0537, x0 = 0.004;
  VelocityEstimator est = make(200.0);
  ASSERT_GE(est.alpha(), kMinAlpha);
  for (int k = 0; k < kSettleTicks; ++k) est.update(quantize(x0 + slope * k * kDt));

  // Each raw difference is a whole number of counts within one count of the slope, and
  // a convex-combination filter stays inside that band once settled.
  const double counts_lo = std::floor(slope * kDt / kQuantum) * kQuantum / kDt;
  const double counts_hi = counts_lo + kQuantum / kDt;
  double sum = 0.0, v_min = counts_hi, v_max = counts_lo;
  for (int k = kSettleTicks; k < kSettleTicks + kWindowTicks; ++k) {
    const double v = est.update(quantize(x0 + slope * k * kDt));
    ASSERT_GE(v, counts_lo - kRampTol) << "tick " << k;
    ASSERT_LE(v, counts_hi + kRampTol) << "tick " << k;
    sum += v;
    v_min = std::min(v_min, v);
    v_max = std::max(v_max, v);
  }
  EXPECT_NEAR(sum / kWindowTicks, slope, kQuantizedMeanTol);
  // And it does smooth. The raw difference is 3 counts with a lone 2 after at least 3
  // 3s (2.83 counts per tick): each lone 2 pulls the estimate down by alpha of its
  // distance to 2 counts, and the next 3s pull it back within (1 − alpha)^3 of the band.
  // So the ripple is alpha of the band, give or take (1 − alpha)^3 of it (2.3 % at
  // 200 Hz); unfiltered it would be the whole band.
  const double band = counts_hi - counts_lo, alpha = est.alpha(), settle = std::pow(1.0 - alpha, 3);
  EXPECT_LE(v_max - v_min, (alpha + settle) * band);
  EXPECT_GE(v_max - v_min, (alpha - settle) * band);
  EXPECT_LT(alpha + settle, 1.0);
}

TEST(VelocityEstimator, SnapshotRestoreReplaysBitwise) {
  auto position_at = [](int k) { return quantize(0.02 * std::sin(0.011 * k)); };
  VelocityEstimator a = make(150.0);
  for (int k = 0; k < 300; ++k) a.update(position_at(k));
  VelocityEstimator b = make(150.0);
  b.set_state(a.state());
  for (int k = 300; k < 900; ++k) {
    const double va = a.update(position_at(k));
    const double vb = b.update(position_at(k));
    ASSERT_EQ(va, vb) << "tick " << k;
  }
}

TEST(VelocityEstimatorParams, DefaultsAreValid) {
  EXPECT_NO_THROW(VelocityEstimatorParams{}.validate("coupling.velocity"));
  EXPECT_NO_THROW(VelocityEstimator(VelocityEstimatorParams{}, kDt));
}

TEST(VelocityEstimatorParams, RejectsNonPositiveOrNonFiniteCutoff) {
  for (double bad : {0.0, -10.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    VelocityEstimatorParams p;
    p.cutoff_hz = bad;
    try {
      p.validate("coupling.velocity");
      ADD_FAILURE() << "no throw for cutoff_hz = " << bad;
    } catch (const std::invalid_argument& ex) {
      EXPECT_THAT(ex.what(), testing::HasSubstr("coupling.velocity.cutoff_hz = ")) << ex.what();
    }
  }
}

TEST(VelocityEstimator, RejectsCutoffAboveNyquistAndBadDt) {
  VelocityEstimatorParams p;
  p.cutoff_hz = 0.5 / kDt;  // exactly Nyquist: allowed
  EXPECT_NO_THROW(VelocityEstimator(p, kDt));
  p.cutoff_hz = 600.0;
  try {
    VelocityEstimator est(p, kDt);
    ADD_FAILURE() << "no throw above Nyquist";
  } catch (const std::invalid_argument& ex) {
    EXPECT_THAT(ex.what(), testing::HasSubstr("cutoff_hz = 600"));
  }
  p.cutoff_hz = 200.0;
  EXPECT_THROW(VelocityEstimator(p, 0.0), std::invalid_argument);
  EXPECT_THROW(VelocityEstimator(p, -kDt), std::invalid_argument);
  EXPECT_THROW(VelocityEstimator(p, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace dyadsim::controllers
