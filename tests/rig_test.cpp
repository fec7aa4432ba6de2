// Physical properties of the ODE rig: what the model promises, not magic numbers.
#include "sim/rig.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

#include "sim/kinematics.h"
#include "tests/rig_fixture.h"
#include "tests/tolerances.h"

namespace dyadsim::sim {
namespace {

using test::lossless_rig;
using test::state_bytes;
using test::wobbly_input;

constexpr Layout kOneHandle{1, 0};

TEST(Rig, StaticCableStretchIsTheTransmittedForceOverTheStiffness) {
  // Finger pushes right with F; the motor holds the handle with the opposite tip force.
  // The rigid mode feels no net force; the cable carries T = F R_h / r_s and stretches
  // by δ = T / k.
  RigParams p = lossless_rig();
  p.handle.cable_damping = 2.0;  // to let the cable mode settle
  Rig rig(p, kOneHandle, {});
  const double f = 1.0;
  RigInput in;
  in.finger_force[0] = f;
  in.motor_torque[0] = motor_torque_for_tip_force(p.handle, -f);
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(rig.step(in));
  const double expected = f * p.handle.handle_radius / (p.handle.sector_radius * p.handle.cable_stiffness);
  EXPECT_NEAR(rig.handle(0).cable_stretch, expected, test::kStaticRelTol * expected);
  EXPECT_NEAR(rig.handle(0).tip_velocity, 0.0, 1e-9);
}

TEST(Rig, MotorAndSectorTurnAtTheTransmissionRatioWithinTheCableCompliance) {
  const RigParams p = lossless_rig();
  Rig rig(p, kOneHandle, {});
  RigInput in;
  in.motor_torque[0] = -0.05 * p.handle.stall_torque;  // drives the handle rightward
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(rig.step(in));
  const HandleTruth t = rig.handle(0);
  ASSERT_GT(t.sector_angle, 0.1);  // it moved, the right way, through many motor turns
  ASSERT_LT(t.motor_angle, -2 * std::numbers::pi);
  // θ_s + θ_m r_p / r_s = δ / r_s exactly by definition of the stretch; the stretch is
  // bounded by the largest cable tension the motor can produce, τ / r_p / k.
  const double max_stretch = std::abs(in.motor_torque[0]) / p.handle.capstan_radius / p.handle.cable_stiffness;
  EXPECT_LE(std::abs(t.cable_stretch), max_stretch * 1.0001);
  const double ratio_error = std::abs(-t.motor_angle / t.sector_angle - p.handle.ratio()) / p.handle.ratio();
  EXPECT_LE(ratio_error, max_stretch / (p.handle.sector_radius * t.sector_angle));
}

TEST(Rig, TipForceAcceleratesTheReflectedInertia) {
  const RigParams p = lossless_rig();
  Rig rig(p, kOneHandle, {});
  RigInput in;
  in.finger_force[0] = 0.3;
  const int ticks = 200;
  for (int k = 0; k < ticks; ++k) ASSERT_TRUE(rig.step(in));
  const double t = ticks * p.control_dt;
  const double a = 2.0 * rig.handle(0).tip_position / (t * t);  // from rest: x = ½ a t²
  EXPECT_NEAR(in.finger_force[0] / a, p.handle.effective_mass(), test::kBareMassRelTol * p.handle.effective_mass());
}

TEST(Rig, ViscousFrictionSetsTheTerminalSpeedOfAPushedHandle) {
  // A constant tip force F against the motor's viscous friction b, felt at the tip as
  // c = b n² (n = r_s / (r_p R_h) motor radians per metre): the handle settles at
  // v = F / c with time constant m / c. Here m / c = 0.05 s, run for 10 of them.
  RigParams p = lossless_rig();
  p.handle.cable_damping = 2.0;  // damps the cable mode the step excites
  const double n = p.handle.ratio() / p.handle.handle_radius;
  const double c = p.handle.effective_mass() / 0.05;  // N·s/m
  p.handle.viscous_friction = c / (n * n);
  ASSERT_NO_THROW(p.validate());
  Rig rig(p, kOneHandle, {});
  RigInput in;
  in.finger_force[0] = 0.03;  // N
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(rig.step(in));
  // exp(−10) of the transient is left, 5e-5 of v.
  const double v = in.finger_force[0] / c;
  EXPECT_NEAR(rig.handle(0).tip_velocity, v, 1e-4 * v);
}

TEST(Rig, ObjectIsAPointMassOnItsSlider) {
  const RigParams p = lossless_rig();
  Rig rig(p, {1, 2}, {});
  RigInput in;
  in.object_force[1] = 0.2;
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(rig.step(in));
  EXPECT_NEAR(rig.object(1).velocity, 0.2 / p.object.mass * 0.1, 1e-12);
  EXPECT_EQ(rig.object(0).position, 0.0);
}

TEST(Rig, ObjectDampingSetsItsTerminalSpeed) {
  // F against −c v on mass m: v → F / c, with time constant m / c = 0.05 s; after 10 of
  // them exp(−10) of the transient is left.
  RigParams p = lossless_rig();
  p.object.damping = p.object.mass / 0.05;  // N·s/m
  Rig rig(p, {1, 1}, {});
  RigInput in;
  in.object_force[0] = 0.2;  // N
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(rig.step(in));
  const double v = in.object_force[0] / p.object.damping;
  EXPECT_NEAR(rig.object(0).velocity, v, 1e-4 * v);
}

TEST(Rig, LosslessRigTurningCoherentlyConservesEnergy) {
  const RigParams p = lossless_rig();
  Rig rig(p, {2, 1}, {});
  rig.place_handle(0, 0.0, 0.2);
  rig.place_handle(1, 0.01, -0.1);
  rig.place_object(0, 0.0, 0.3);
  const double e0 = rig.energy();
  const RigInput none;
  for (int k = 0; k < 10000; ++k) ASSERT_TRUE(rig.step(none));
  EXPECT_NEAR(rig.energy(), e0, test::kEnergyRelDrift * e0);
  EXPECT_LT(rig.handle(0).motor_angle, -20.0);  // many motor turns
}

TEST(Rig, UnforcedRigIsPassiveWhenTheCableRings) {
  // Rotor set spinning against a sector at rest: the cable rings. No input, so the
  // energy may only go down (cable damping, and the implicit step's own dissipation).
  RigParams p = lossless_rig();
  Rig rig(p, kOneHandle, {});
  RigState s = rig.state();
  s.handles[0].motor_velocity = 5.0;
  rig.set_state(s);
  double e = rig.energy();
  const RigInput none;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(rig.step(none));
    const double e1 = rig.energy();
    ASSERT_LE(e1, e * (1 + test::kEnergyRoundoff)) << "tick " << k;
    e = e1;
  }
}

TEST(Rig, MotorTorqueSaturatesAtTheStallTorque) {
  const RigParams p = lossless_rig();
  Rig rig(p, kOneHandle, {});
  RigInput in;
  in.motor_torque[0] = -10.0 * p.handle.stall_torque;
  ASSERT_TRUE(rig.step(in));
  EXPECT_EQ(rig.handle(0).motor_torque, -p.handle.stall_torque);
  EXPECT_EQ(rig.diagnostics().saturated_ticks, 1);
  in.motor_torque[0] = 0.5 * p.handle.stall_torque;
  ASSERT_TRUE(rig.step(in));
  EXPECT_EQ(rig.handle(0).motor_torque, 0.5 * p.handle.stall_torque);
  EXPECT_EQ(rig.diagnostics().saturated_ticks, 1);
}

TEST(Rig, CoulombFrictionHoldsTheHandleBelowItsBreakawayForce) {
  RigParams p;
  p.handle.force_noise_sd = 0.0;
  Rig rig(p, kOneHandle, {});
  const double breakaway = p.handle.coulomb_friction * p.handle.ratio() / p.handle.handle_radius;
  RigInput in;
  in.finger_force[0] = 0.9 * breakaway;
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(rig.step(in));
  EXPECT_LT(std::abs(rig.handle(0).tip_position), 1e-6);
  in.finger_force[0] = 1.5 * breakaway;
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(rig.step(in));
  EXPECT_GT(rig.handle(0).tip_position, 1e-4);
}

TEST(Rig, EncoderCountsTheMotorShaftInStepsOfOneCount) {
  const RigParams p;
  Rig rig(p, kOneHandle, {});
  const double step = encoder_step_tip(p.handle);
  EXPECT_NEAR(step, 2 * std::numbers::pi / 2000 / p.handle.ratio() * 0.09, 1e-15);
  // Move the handle across 40 counts in small increments: counts change by at most one,
  // and the firmware's position is always within one step of the truth.
  std::int64_t last = 0;
  for (int i = 0; i <= 400; ++i) {
    const double x = -0.1 * step * i;  // leftward: the motor turns positive
    rig.place_handle(0, x, 0.0);
    const std::int64_t c = rig.sensors(0).encoder_counts;
    EXPECT_LE(std::abs(c - last), 1);
    EXPECT_LE(std::abs(tip_position_from_counts(p.handle, c) - x), step * (1 + 1e-9));
    last = c;
  }
  EXPECT_NEAR(static_cast<double>(last), 40.0, 1.0);
}

TEST(Rig, ForceSensorFollowsItsFirstOrderBandwidthWithStatedNoise) {
  RigParams p;
  p.handle.force_noise_sd = 0.0;
  Rig rig(p, kOneHandle, {});
  RigInput in;
  in.finger_force[0] = 1.0;
  for (int k = 1; k <= 10; ++k) {
    ASSERT_TRUE(rig.step(in));
    const double expected = 1.0 - std::exp(-2 * std::numbers::pi * p.handle.force_bandwidth_hz * k * p.control_dt);
    EXPECT_NEAR(rig.sensors(0).force, expected, 1e-12);
  }
  // With noise: the reading scatters around the filtered force with the stated SD.
  p.handle.force_noise_sd = 0.05;
  Rig noisy(p, kOneHandle, {.seed = 5});
  const RigInput none;
  double s2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(noisy.step(none));
    s2 += noisy.sensors(0).force * noisy.sensors(0).force;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 0.05, 0.05 * 0.03);
}

TEST(Rig, SameInputsGiveBitIdenticalTrajectories) {
  const RigParams p;
  Rig a(p, {4, 2}, {.seed = 3});
  Rig b(p, {4, 2}, {.seed = 3});
  for (std::int64_t k = 0; k < 3000; ++k) {
    ASSERT_TRUE(a.step(wobbly_input(k)));
    ASSERT_TRUE(b.step(wobbly_input(k)));
  }
  EXPECT_EQ(state_bytes(a.state()), state_bytes(b.state()));
}

TEST(Rig, SnapshotRestoreReplaysBitForBitInTheSameAndInAFreshRig) {
  const RigParams p;
  Rig a(p, {4, 2}, {.seed = 3});
  for (std::int64_t k = 0; k < 1500; ++k) ASSERT_TRUE(a.step(wobbly_input(k)));
  const RigState snap = a.state();
  for (std::int64_t k = 1500; k < 3000; ++k) ASSERT_TRUE(a.step(wobbly_input(k)));
  const auto reference = state_bytes(a.state());

  a.set_state(snap);  // the same world, whose joints have moved on since
  for (std::int64_t k = 1500; k < 3000; ++k) ASSERT_TRUE(a.step(wobbly_input(k)));
  EXPECT_EQ(state_bytes(a.state()), reference);

  Rig fresh(p, {4, 2}, {.seed = 3});  // a new world, never stepped
  fresh.set_state(snap);
  for (std::int64_t k = 1500; k < 3000; ++k) ASSERT_TRUE(fresh.step(wobbly_input(k)));
  EXPECT_EQ(state_bytes(fresh.state()), reference);
  EXPECT_EQ(fresh.tick(), 3000);
}

TEST(Rig, RigsSteppedInParallelThreadsMatchASequentialRun) {
  const RigParams p;
  auto run = [&p](std::vector<unsigned char>& out) {
    Rig r(p, {4, 2}, {.seed = 9});
    for (std::int64_t k = 0; k < 2000; ++k) r.step(wobbly_input(k));
    out = state_bytes(r.state());
  };
  std::vector<unsigned char> seq, t1, t2;
  run(seq);
  std::thread a(run, std::ref(t1)), b(run, std::ref(t2));
  a.join();
  b.join();
  EXPECT_EQ(t1, seq);
  EXPECT_EQ(t2, seq);
}

TEST(Rig, NonFiniteInputIsReportedAndFreezesTheRig) {
  Rig rig(RigParams{}, kOneHandle, {});
  RigInput in;
  in.finger_force[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(rig.step(in));
  EXPECT_TRUE(rig.diagnostics().diverged);
  EXPECT_THAT(rig.diagnostics().what, testing::HasSubstr("handle 0"));
  const std::int64_t tick = rig.tick();
  EXPECT_FALSE(rig.step(RigInput{}));
  EXPECT_EQ(rig.tick(), tick);
}

TEST(Rig, RunawayIsReportedWithTheSpeed) {
  Rig rig(RigParams{}, kOneHandle, {});
  RigInput in;
  in.finger_force[0] = 1e6;
  bool ok = true;
  for (int k = 0; k < 100 && ok; ++k) ok = rig.step(in);
  EXPECT_FALSE(ok);
  EXPECT_THAT(rig.diagnostics().what, testing::HasSubstr("rig.divergence_speed"));
}

TEST(Rig, BadLayoutIsRejected) {
  EXPECT_THROW(Rig(RigParams{}, {0, 0}, {}), std::invalid_argument);
  EXPECT_THROW(Rig(RigParams{}, {5, 0}, {}), std::invalid_argument);
  EXPECT_THROW(Rig(RigParams{}, {1, 3}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace dyadsim::sim
