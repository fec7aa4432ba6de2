// Properties of the minimum-jerk trajectory: rest-to-rest boundary conditions, peak
// velocity, point symmetry about mid-time, and derivatives consistent with position.
#include "controllers/min_jerk.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dyadsim::controllers {
namespace {

// Exact-arithmetic identities evaluated in double: a few roundings of O(1) quantities.
constexpr double kExactTol = 1e-12;
// Central-difference step, s. Truncation error is h²/6 times the next derivative: with
// |jerk| <= 60 |D|/T³ ≈ 12 m/s³ and |snap| <= 360 |D|/T⁴ ≈ 88 m/s⁴ for the trajectories
// below, that is <= 2e-10 m/s and 1.5e-9 m/s²; rounding adds ≈ eps·|x|/h ≈ 1e-11.
constexpr double kDiffStep = 1e-5;
constexpr double kVelocityDiffTol = 1e-8;      // m/s
constexpr double kAccelerationDiffTol = 1e-8;  // m/s²
constexpr int kSamples = 200;                  // interior sample points per trajectory

// Forward reach with a non-zero start time, and a backward one.
const MinJerk kForward = min_jerk_from(0.02, 0.12, 0.3, 0.8);
const MinJerk kBackward = min_jerk_from(0.05, -0.04, -1.0, 0.6);

class MinJerkProperties : public testing::TestWithParam<MinJerk> {};

TEST_P(MinJerkProperties, AtRestAtBothEnds) {
  const MinJerk m = GetParam();
  const MinJerk::Sample start = m.at(m.t0);
  EXPECT_EQ(start.position, m.x0);
  EXPECT_EQ(start.velocity, 0.0);
  EXPECT_EQ(start.acceleration, 0.0);
  const MinJerk::Sample end = m.at(m.t0 + m.duration);
  EXPECT_EQ(end.position, m.x1);
  EXPECT_EQ(end.velocity, 0.0);
  EXPECT_EQ(end.acceleration, 0.0);
}

TEST_P(MinJerkProperties, ContinuousIntoTheEnds) {
  // Just inside each end the state is already close to rest (velocity ~ s², acc ~ s).
  const MinJerk m = GetParam();
  const double ds = 1e-4;
  const MinJerk::Sample a = m.at(m.t0 + ds * m.duration);
  const MinJerk::Sample b = m.at(m.t0 + (1.0 - ds) * m.duration);
  const double D = m.x1 - m.x0, T = m.duration;
  EXPECT_NEAR(a.position, m.x0, 10.0 * std::abs(D) * ds * ds * ds);
  EXPECT_NEAR(b.position, m.x1, 10.0 * std::abs(D) * ds * ds * ds);
  EXPECT_NEAR(a.velocity, 0.0, 30.0 * std::abs(D) / T * ds * ds);
  EXPECT_NEAR(b.velocity, 0.0, 30.0 * std::abs(D) / T * ds * ds);
  EXPECT_NEAR(a.acceleration, 0.0, 60.0 * std::abs(D) / (T * T) * ds);
  EXPECT_NEAR(b.acceleration, 0.0, 60.0 * std::abs(D) / (T * T) * ds);
}

TEST_P(MinJerkProperties, AtRestBeforeAndAfter) {
  const MinJerk m = GetParam();
  for (double dt : {1e-9, 0.01, 1.0, 100.0}) {
    const MinJerk::Sample before = m.at(m.t0 - dt);
    EXPECT_EQ(before.position, m.x0);
    EXPECT_EQ(before.velocity, 0.0);
    EXPECT_EQ(before.acceleration, 0.0);
    EXPECT_FALSE(m.done(m.t0 - dt));
    const MinJerk::Sample after = m.at(m.t0 + m.duration + dt);
    EXPECT_EQ(after.position, m.x1);
    EXPECT_EQ(after.velocity, 0.0);
    EXPECT_EQ(after.acceleration, 0.0);
    EXPECT_TRUE(m.done(m.t0 + m.duration + dt));
  }
  EXPECT_FALSE(m.done(m.t0 + 0.5 * m.duration));
  EXPECT_TRUE(m.done(m.t0 + m.duration));
}

TEST_P(MinJerkProperties, PeakVelocityAtMidTimeIsTheMaximum) {
  const MinJerk m = GetParam();
  const double D = m.x1 - m.x0, T = m.duration;
  EXPECT_NEAR(m.peak_velocity(), 1.875 * D / T, kExactTol);
  EXPECT_NEAR(m.at(m.t0 + 0.5 * T).velocity, m.peak_velocity(), kExactTol);
  // Everywhere else the speed is lower, and it never reverses.
  for (int i = 0; i <= kSamples; ++i) {
    const double v = m.at(m.t0 + T * i / kSamples).velocity;
    ASSERT_LE(std::abs(v), std::abs(m.peak_velocity()) + kExactTol) << "sample " << i;
    ASSERT_GE(v * D, 0.0) << "sample " << i;
  }
}

TEST_P(MinJerkProperties, PointSymmetricAboutMidTime) {
  const MinJerk m = GetParam();
  const double mid_t = m.t0 + 0.5 * m.duration;
  const double mid_x = 0.5 * (m.x0 + m.x1);
  EXPECT_NEAR(m.at(mid_t).position, mid_x, kExactTol);
  EXPECT_NEAR(m.at(mid_t).acceleration, 0.0, kExactTol);
  for (int i = 1; i < kSamples / 2; ++i) {
    const double tau = m.duration * i / kSamples;
    const MinJerk::Sample early = m.at(mid_t - tau), late = m.at(mid_t + tau);
    ASSERT_NEAR(early.position - mid_x, -(late.position - mid_x), kExactTol) << "tau " << tau;
    ASSERT_NEAR(early.velocity, late.velocity, kExactTol) << "tau " << tau;
    ASSERT_NEAR(early.acceleration, -late.acceleration, kExactTol) << "tau " << tau;
  }
}

TEST_P(MinJerkProperties, VelocityIsDerivativeOfPosition) {
  const MinJerk m = GetParam();
  // Interior points only: the central difference straddling an end would see the jerk jump.
  for (int i = 1; i < kSamples; ++i) {
    const double t = m.t0 + m.duration * i / kSamples;
    const double numeric = (m.at(t + kDiffStep).position - m.at(t - kDiffStep).position) / (2.0 * kDiffStep);
    ASSERT_NEAR(m.at(t).velocity, numeric, kVelocityDiffTol) << "t = " << t;
  }
}

TEST_P(MinJerkProperties, AccelerationIsDerivativeOfVelocity) {
  const MinJerk m = GetParam();
  for (int i = 1; i < kSamples; ++i) {
    const double t = m.t0 + m.duration * i / kSamples;
    const double numeric = (m.at(t + kDiffStep).velocity - m.at(t - kDiffStep).velocity) / (2.0 * kDiffStep);
    ASSERT_NEAR(m.at(t).acceleration, numeric, kAccelerationDiffTol) << "t = " << t;
  }
}

TEST_P(MinJerkProperties, PositionMovesMonotonicallyBetweenEnds) {
  const MinJerk m = GetParam();
  const double lo = std::fmin(m.x0, m.x1), hi = std::fmax(m.x0, m.x1);
  double previous = m.x0;
  for (int i = 0; i <= kSamples; ++i) {
    const double x = m.at(m.t0 + m.duration * i / kSamples).position;
    ASSERT_GE(x, lo);
    ASSERT_LE(x, hi);
    ASSERT_GE((x - previous) * (m.x1 - m.x0), 0.0) << "sample " << i;
    previous = x;
  }
}

INSTANTIATE_TEST_SUITE_P(Reaches, MinJerkProperties, testing::Values(kForward, kBackward),
                         [](const testing::TestParamInfo<MinJerk>& info) {
                           return info.param.x1 > info.param.x0 ? "Forward" : "Backward";
                         });

TEST(MinJerk, ZeroDistanceStaysPut) {
  const MinJerk m = min_jerk_from(0.07, 0.07, 0.0, 0.5);
  for (int i = -10; i <= kSamples + 10; ++i) {
    const MinJerk::Sample s = m.at(0.5 * i / kSamples);
    ASSERT_EQ(s.position, 0.07);
    ASSERT_EQ(s.velocity, 0.0);
    ASSERT_EQ(s.acceleration, 0.0);
  }
  EXPECT_EQ(m.peak_velocity(), 0.0);
}

// The time a reach takes to cover a fraction of its way inverts the trajectory itself.
TEST(MinJerk, TimeFractionInvertsTheProfile) {
  const MinJerk m = min_jerk_from(0.0, 1.0, 0.0, 1.0);  // position = the covered fraction
  for (double f : {0.0, 0.01, 0.25, 0.3, 0.5, 0.75, 0.99, 1.0})
    EXPECT_NEAR(m.at(min_jerk_time_fraction(f)).position, f, kExactTol) << f;
  EXPECT_NEAR(min_jerk_time_fraction(0.5), 0.5, kExactTol);  // point symmetry about mid-time
  EXPECT_EQ(min_jerk_time_fraction(-1.0), 0.0);
  EXPECT_EQ(min_jerk_time_fraction(2.0), 1.0);
}

// Joining a movement under way: the reach starts with the hand's velocity, ends at rest on
// x1, and its jerk is the least of all quintics with those ends, so it is the
// Flash & Hogan polynomial for (x0, v0, 0) -> (x1, 0, 0).
TEST(MinJerk, MovingStartKeepsItsVelocityAndEndsAtRest) {
  const MinJerk m = min_jerk_from(0.004, 0.025, 2.0, 0.4, 0.08);
  const MinJerk::Sample start = m.at(m.t0);
  EXPECT_EQ(start.position, m.x0);
  EXPECT_EQ(start.velocity, m.v0);
  EXPECT_EQ(start.acceleration, 0.0);
  const MinJerk::Sample end = m.at(m.t0 + m.duration);
  EXPECT_EQ(end.position, m.x1);
  EXPECT_EQ(end.velocity, 0.0);
  // Just before the end, velocity and acceleration have fallen to near zero continuously.
  const MinJerk::Sample near_end = m.at(m.t0 + m.duration - 1e-6);
  EXPECT_NEAR(near_end.position, m.x1, 1e-12);
  EXPECT_NEAR(near_end.velocity, 0.0, 1e-9);
  // Not started: at rest where it will start.
  EXPECT_EQ(m.at(m.t0 - 0.1).velocity, 0.0);
  EXPECT_EQ(m.at(m.t0 - 0.1).position, m.x0);
  // The closed form x0 + v0 τ + c3 τ³ + c4 τ⁴ + c5 τ⁵ of the boundary-value problem.
  const double T = m.duration, d = m.x1 - m.x0, v0 = m.v0;
  const double c3 = (10 * d - 6 * v0 * T) / std::pow(T, 3), c4 = (-15 * d + 8 * v0 * T) / std::pow(T, 4),
               c5 = (6 * d - 3 * v0 * T) / std::pow(T, 5);
  for (int i = 0; i <= kSamples; ++i) {
    const double tau = T * i / kSamples;
    const double x = m.x0 + v0 * tau + c3 * std::pow(tau, 3) + c4 * std::pow(tau, 4) + c5 * std::pow(tau, 5);
    // Rounding of two polynomial forms of values of order 0.03 m: a few ulps.
    ASSERT_NEAR(m.at(m.t0 + tau).position, x, 1e-15) << "tau " << tau;
    const double h = 1e-6;
    if (i > 0 && i < kSamples) {
      const double numeric = (m.at(m.t0 + tau + h).position - m.at(m.t0 + tau - h).position) / (2 * h);
      ASSERT_NEAR(m.at(m.t0 + tau).velocity, numeric, 1e-7) << "tau " << tau;
    }
  }
}

TEST(MinJerk, FromRestIsTheClassicReachBitForBit) {
  const MinJerk rest = min_jerk_from(0.02, 0.12, 0.3, 0.8), moving0 = min_jerk_from(0.02, 0.12, 0.3, 0.8, 0.0);
  for (int i = 0; i <= kSamples; ++i) {
    const double t = 0.3 + 0.8 * i / kSamples;
    const double p = (t - 0.3) / 0.8, shape = p * p * p * (10 - 15 * p + 6 * p * p);
    ASSERT_NEAR(rest.at(t).position, 0.02 + 0.1 * shape, 1e-15);
    ASSERT_EQ(rest.at(t).position, moving0.at(t).position);
  }
}

// Expects min_jerk_from to throw a message naming "min_jerk.<field>".
template <typename F>
void expect_rejected(F&& make, const std::string& field) {
  try {
    make();
    ADD_FAILURE() << "no throw for " << field;
  } catch (const std::invalid_argument& ex) {
    EXPECT_THAT(ex.what(), testing::HasSubstr("min_jerk." + field + " = ")) << ex.what();
  }
}

TEST(MinJerkFrom, RejectsBadInput) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  expect_rejected([] { min_jerk_from(0.0, 0.1, 0.0, 0.0); }, "duration");
  expect_rejected([] { min_jerk_from(0.0, 0.1, 0.0, -1.0); }, "duration");
  expect_rejected([&] { min_jerk_from(0.0, 0.1, 0.0, kNaN); }, "duration");
  expect_rejected([&] { min_jerk_from(0.0, 0.1, 0.0, kInf); }, "duration");
  expect_rejected([&] { min_jerk_from(kNaN, 0.1, 0.0, 1.0); }, "x0");
  expect_rejected([&] { min_jerk_from(0.0, -kInf, 0.0, 1.0); }, "x1");
  expect_rejected([&] { min_jerk_from(0.0, 0.1, kInf, 1.0); }, "t0");
  expect_rejected([&] { min_jerk_from(0.0, 0.1, 0.0, 1.0, kNaN); }, "v0");
  const double big = std::numeric_limits<double>::max();
  expect_rejected([&] { min_jerk_from(-big, big, 0.0, 1.0); }, "x1 - x0");
}

}  // namespace
}  // namespace dyadsim::controllers
