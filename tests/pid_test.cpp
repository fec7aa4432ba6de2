// Properties of the discrete PID: each term does what its gain promises, saturation is
// honoured, anti-windup lets the output leave saturation at once, bad gains are named.
#include "controllers/pid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dyadsim::controllers {
namespace {

constexpr double kDt = 0.001;  // s: the 1 kHz control loop
// Relative tolerance for sums of a few thousand products (≈ 1e3 roundings of 1e-16).
constexpr double kRelTol = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PidGains gains(double kp, double ki, double kd) {
  PidGains g;
  g.kp = kp;
  g.ki = ki;
  g.kd = kd;
  return g;
}

// The textbook integrator without anti-windup, as the reference anti-windup is judged by.
struct NaivePi {
  double kp, ki, limit, integral = 0.0;
  double update(double e, double dt) {
    integral += ki * e * dt;
    return std::clamp(kp * e + integral, -limit, limit);
  }
};

TEST(Pid, ProportionalOnlyOutputIsKpTimesError) {
  Pid pid(gains(250.0, 0.0, 0.0));
  for (double e : {-0.02, -1e-6, 0.0, 3e-4, 0.01}) {
    EXPECT_DOUBLE_EQ(pid.update(e, 0.0, kDt), 250.0 * e) << "e = " << e;
  }
  EXPECT_EQ(pid.integral_term(), 0.0);
}

TEST(Pid, DerivativeOnlyOutputIsKdTimesErrorRate) {
  Pid pid(gains(0.0, 0.0, 3.0));
  for (double rate : {-0.5, 0.0, 0.2}) {
    EXPECT_DOUBLE_EQ(pid.update(0.01, rate, kDt), 3.0 * rate) << "rate = " << rate;
  }
}

TEST(Pid, IntegralAccumulatesKiTimesErrorTimesDt) {
  const double kp = 10.0, ki = 40.0, e = 0.003;
  Pid pid(gains(kp, ki, 0.0));
  const int n = 2000;
  double u = 0.0;
  for (int k = 1; k <= n; ++k) {
    u = pid.update(e, 0.0, kDt);
    const double expected_integral = k * ki * e * kDt;
    ASSERT_NEAR(pid.integral_term(), expected_integral, kRelTol * expected_integral) << "tick " << k;
  }
  // The output is the sum of the terms, the integral including this tick.
  EXPECT_NEAR(u, kp * e + n * ki * e * kDt, kRelTol * std::abs(u));
}

TEST(Pid, IntegralTermClampedToIntegralLimit) {
  PidGains g = gains(0.0, 100.0, 0.0);
  g.integral_limit = 0.5;
  Pid pid(g);
  for (int k = 0; k < 1000; ++k) pid.update(1.0, 0.0, kDt);  // unclamped: 100 output units
  EXPECT_EQ(pid.integral_term(), g.integral_limit);
  for (int k = 0; k < 1000; ++k) pid.update(-1.0, 0.0, kDt);
  EXPECT_EQ(pid.integral_term(), -g.integral_limit);
}

TEST(Pid, OutputSaturationHonoured) {
  PidGains g = gains(1000.0, 500.0, 20.0);
  g.output_limit = 2.5;
  Pid pid(g);
  for (int k = 0; k < 500; ++k) {
    const double e = 0.05 * std::sin(0.02 * k);
    const double u = pid.update(e, 0.05 * 0.02 / kDt * std::cos(0.02 * k), kDt);
    ASSERT_LE(std::abs(u), g.output_limit) << "tick " << k;
  }
  // Far from the setpoint the output sits exactly at the limit, with the error's sign.
  EXPECT_EQ(pid.update(1.0, 0.0, kDt), g.output_limit);
  EXPECT_EQ(pid.update(-1.0, 0.0, kDt), -g.output_limit);
}

// The windup scenario: a small P term, so that only the integral saturates the output,
// then a long saturated stretch, then the error changes sign.
TEST(Pid, AntiWindupLeavesSaturationPromptlyWhenErrorChangesSign) {
  const double kp = 0.1, ki = 10.0, limit = 1.0;
  PidGains g = gains(kp, ki, 0.0);
  g.output_limit = limit;  // integral_limit left infinite: conditional integration alone
  Pid pid(g);
  NaivePi naive{kp, ki, limit};

  const double e_push = 1.0;  // saturates after ≈ (limit - kp e) / (ki e) = 0.09 s
  const int saturated_ticks = 5000;  // 5 s
  for (int k = 0; k < saturated_ticks; ++k) {
    pid.update(e_push, 0.0, kDt);
    naive.update(e_push, kDt);
  }
  // Both deliver the full output (ours up to rounding of p + i = limit)...
  ASSERT_NEAR(pid.update(e_push, 0.0, kDt), limit, kRelTol * limit);
  ASSERT_EQ(naive.update(e_push, kDt), limit);
  // ...but ours integrated only up to the edge of saturation, the naive one kept charging.
  EXPECT_NEAR(pid.integral_term(), limit - kp * e_push, kRelTol * limit);
  EXPECT_GT(naive.integral, 40.0 * limit);

  // Reverse the error: count ticks until each leaves saturation.
  const double e_back = -0.1;
  auto ticks_to_leave = [&](auto&& step) {
    int k = 0;
    while (k < 100000 && step() >= limit * (1.0 - kRelTol)) ++k;
    return k;
  };
  const int ours = ticks_to_leave([&] { return pid.update(e_back, 0.0, kDt); });
  const int theirs = ticks_to_leave([&] { return naive.update(e_back, kDt); });
  EXPECT_EQ(ours, 0) << "should leave saturation on the first reversed tick";
  // The naive integrator must first unwind its stored charge, at ki |e_back| per second.
  const double unwind_s = (naive.integral + kp * e_back - limit) / (ki * std::abs(e_back));
  EXPECT_GE(theirs, static_cast<int>(0.99 * unwind_s / kDt));
  EXPECT_GT(theirs, 1000 * (ours + 1));
}

TEST(Pid, SaturatedOutputAcceptsIncrementTowardLinearRange) {
  // Saturated positive by the D term while the error is negative: the integrator's
  // increment pulls the output back toward the linear range, so it is not held.
  PidGains g = gains(100.0, 50.0, 10.0);
  g.output_limit = 1.0;
  Pid pid(g);
  pid.set_state({0.4});
  const double e = -0.01, rate = 1.0;  // P = -1, I = 0.4, D = 10: saturated at +1
  EXPECT_EQ(pid.update(e, rate, kDt), g.output_limit);
  EXPECT_NEAR(pid.integral_term(), 0.4 + g.ki * e * kDt, kRelTol);

  // The same saturation with a positive error: the increment would push deeper, and
  // P + D alone already exceed the limit, so the integral is held.
  pid.set_state({0.4});
  EXPECT_EQ(pid.update(-e, rate, kDt), g.output_limit);
  EXPECT_EQ(pid.integral_term(), 0.4);
}

TEST(Pid, ResetClearsIntegral) {
  Pid pid(gains(1.0, 10.0, 0.0));
  for (int k = 0; k < 100; ++k) pid.update(0.5, 0.0, kDt);
  ASSERT_GT(pid.integral_term(), 0.0);
  pid.reset();
  EXPECT_EQ(pid.integral_term(), 0.0);
  EXPECT_EQ(pid.state().integral, 0.0);
}

TEST(Pid, SnapshotRestoreReplaysBitwise) {
  PidGains g = gains(300.0, 80.0, 4.0);
  g.output_limit = 1.5;
  g.integral_limit = 0.7;
  auto error_at = [](int k) { return 0.01 * std::sin(0.013 * k) + 0.004; };
  Pid a(g);
  for (int k = 0; k < 700; ++k) a.update(error_at(k), 0.0, kDt);
  const Pid::State snap = a.state();
  Pid b(g);
  b.set_state(snap);
  for (int k = 700; k < 1500; ++k) {
    const double ua = a.update(error_at(k), 0.1, kDt);
    const double ub = b.update(error_at(k), 0.1, kDt);
    ASSERT_EQ(ua, ub) << "tick " << k;
  }
  EXPECT_EQ(a.state().integral, b.state().integral);
}

TEST(PidGains, DefaultsAreValid) { EXPECT_NO_THROW(PidGains{}.validate("pid")); }

TEST(PidGains, InfiniteLimitsAllowed) {
  PidGains g = gains(1.0, 1.0, 1.0);
  g.integral_limit = kInf;
  g.output_limit = kInf;
  EXPECT_NO_THROW(g.validate("pid"));
  g.integral_limit = 0.0;  // integral disabled: allowed
  EXPECT_NO_THROW(g.validate("pid"));
}

// Expects validate() to throw a message naming "coupling.pid.<field>".
void expect_rejected(const PidGains& g, const std::string& field) {
  try {
    g.validate("coupling.pid");
    ADD_FAILURE() << "no throw for " << field;
  } catch (const std::invalid_argument& ex) {
    EXPECT_THAT(ex.what(), testing::HasSubstr("coupling.pid." + field + " = ")) << ex.what();
  }
}

TEST(PidGains, RejectsNegativeGains) {
  PidGains g;
  g.kp = -1.0;
  expect_rejected(g, "kp");
  g = PidGains{};
  g.ki = -1.0;
  expect_rejected(g, "ki");
  g = PidGains{};
  g.kd = -1.0;
  expect_rejected(g, "kd");
}

TEST(PidGains, MessageGivesFieldValueAndRange) {
  PidGains g;
  g.kp = -1.0;
  try {
    g.validate("coupling.pid");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& ex) {
    EXPECT_THAT(ex.what(), testing::HasSubstr("coupling.pid.kp = -1: must be in [0, inf) N/m"));
  }
}

TEST(PidGains, RejectsNaNEverywhere) {
  PidGains g;
  g.kp = kNaN;
  expect_rejected(g, "kp");
  g = PidGains{};
  g.ki = kNaN;
  expect_rejected(g, "ki");
  g = PidGains{};
  g.kd = kNaN;
  expect_rejected(g, "kd");
  g = PidGains{};
  g.integral_limit = kNaN;
  expect_rejected(g, "integral_limit");
  g = PidGains{};
  g.output_limit = kNaN;
  expect_rejected(g, "output_limit");
}

TEST(PidGains, RejectsInfiniteGains) {
  PidGains g;
  g.kd = kInf;
  expect_rejected(g, "kd");
}

TEST(PidGains, RejectsBadLimits) {
  PidGains g;
  g.output_limit = 0.0;
  expect_rejected(g, "output_limit");
  g.output_limit = -2.0;
  expect_rejected(g, "output_limit");
  g = PidGains{};
  g.integral_limit = -0.1;
  expect_rejected(g, "integral_limit");
}

TEST(Pid, ConstructorValidatesGains) {
  EXPECT_THROW(Pid(gains(-1.0, 0.0, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace dyadsim::controllers
