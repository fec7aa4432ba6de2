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
  const double big = std::numeric_limits<double>::max();
  expect_rejected([&] { min_jerk_from(-big, big, 0.0, 1.0); }, "x1 - x0");
}

}  // namespace
}  // namespace dyadsim::controllers
