// The coupling of handles and objects under the 1 kHz controller, per condition.
#include "controllers/closed_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/kinematics.h"
#include "tests/rig_fixture.h"
#include "tests/tolerances.h"

namespace dyadsim::controllers {
namespace {

constexpr std::array<double, sim::kMaxHandles> kNoForce{};

TEST(Topology, EachConditionWiresTheHandlesAsThePaper) {
  const Topology hfop = topology(Condition::kHfop);
  EXPECT_EQ(hfop.layout.handles, 2);
  EXPECT_EQ(hfop.layout.objects, 1);
  EXPECT_EQ(hfop.groups[0].handle_count, 2);

  const Topology hrp = topology(Condition::kHrp);
  EXPECT_EQ(hrp.layout.handles, 4);
  EXPECT_EQ(hrp.layout.objects, 2);
  for (int human = 0; human < 2; ++human) {  // human k shares its object with robot k
    const Group& g = hrp.groups[hrp.group_of_handle[human]];
    EXPECT_EQ(g.handle_count, 2);
    EXPECT_EQ(hrp.roles[g.handles[1]], Role::kRobot);
    EXPECT_EQ(g.handles[1], human + 2);
  }
  const Topology alone = topology(Condition::kAlone);
  EXPECT_EQ(alone.layout.objects, 2);
  EXPECT_NE(alone.group_of_handle[0], alone.group_of_handle[1]);

  const Topology robot = topology(Condition::kRobotAlone);
  EXPECT_EQ(robot.layout.handles, 1);
  EXPECT_EQ(robot.roles[0], Role::kRobot);
  for (Condition c : kAllConditions) EXPECT_EQ(condition_from_string(to_string(c)), c);
  EXPECT_FALSE(condition_from_string("hfop").has_value());
}

TEST(Coupling, HfopHoldsTheHandlesWithin1mmUnder1NOpposingForces) {
  ClosedLoop loop(sim::RigParams{}, ControlParams{}, Condition::kHfop, {});
  std::array<double, sim::kMaxHandles> f{1.0, -1.0};
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(loop.tick(f));
    worst = std::max(worst, std::abs(loop.rig().handle(0).tip_position - loop.rig().handle(1).tip_position));
  }
  EXPECT_LT(worst, test::kHfopMismatch);
  EXPECT_GT(worst, 0.0);  // the coupling is stiff, not rigid
}

TEST(Coupling, AtRestTheObjectSitsAtTheMeanOfItsHandles) {
  // Two people holding the handles 6 mm apart (fingers as stiff springs): the object,
  // the cursor both see, settles at their mean, as the paper defines it.
  ClosedLoop loop(sim::RigParams{}, ControlParams{}, Condition::kHfop, {});
  const double k_finger = 500.0, b_finger = 2.0;  // N/m, N·s/m
  for (int k = 0; k < 3000; ++k) {
    std::array<double, sim::kMaxHandles> f{};
    const sim::HandleTruth h0 = loop.rig().handle(0), h1 = loop.rig().handle(1);
    f[0] = k_finger * (0.003 - h0.tip_position) - b_finger * h0.tip_velocity;
    f[1] = k_finger * (-0.003 - h1.tip_position) - b_finger * h1.tip_velocity;
    ASSERT_TRUE(loop.tick(f));
  }
  const double mean = 0.5 * (loop.controller().measured_position(0) + loop.controller().measured_position(1));
  EXPECT_NEAR(loop.cursor(0), mean, 2 * sim::encoder_step_tip(sim::HandleParams{}));
  EXPECT_EQ(loop.cursor(0), loop.cursor(1));
}

TEST(Coupling, NoGrowingOscillationOver60sInAnyCondition) {
  for (Condition c : kAllConditions) {
    ClosedLoop loop(sim::RigParams{}, ControlParams{}, c, {});
    const Topology& t = loop.topology();
    for (int h = 0; h < t.layout.handles; ++h) loop.rig().place_handle(h, 0.002 * (h + 1), 0.0);
    auto worst_error = [&] {
      double w = 0.0;
      for (int h = 0; h < t.layout.handles; ++h)
        w = std::max(w, std::abs(loop.rig().handle(h).tip_position - loop.cursor(h)));
      return w;
    };
    double early = 0.0, late = 0.0;
    for (int k = 0; k < 60000; ++k) {
      ASSERT_TRUE(loop.tick(kNoForce)) << to_string(c) << ": " << loop.rig().diagnostics().what;
      if (k < 1000) early = std::max(early, worst_error());
      if (k >= 50000) late = std::max(late, worst_error());
    }
    EXPECT_LT(late, early) << to_string(c);
    EXPECT_LT(late, 3 * sim::encoder_step_tip(sim::HandleParams{})) << to_string(c);
  }
}

TEST(Coupling, CommandsStayWithinTheMotorAndTheObjectFeelsTheReaction) {
  ClosedLoop loop(sim::RigParams{}, ControlParams{}, Condition::kHrp, {});
  loop.rig().place_handle(0, 0.02, 0.0);  // far from the object: the PID saturates
  ASSERT_TRUE(loop.tick(kNoForce));
  const CouplingOutput& out = loop.last_output();
  const double limit = sim::max_tip_force(sim::HandleParams{});
  for (int h = 0; h < 4; ++h) EXPECT_LE(std::abs(out.handle_force[h]), limit);
  EXPECT_DOUBLE_EQ(out.command.object_force[0], -(out.handle_force[0] + out.handle_force[2]));
  EXPECT_DOUBLE_EQ(out.command.object_force[1], -(out.handle_force[1] + out.handle_force[3]));
  // The clamp is the controller's, so the rig clipped nothing; the loop counts the tick.
  EXPECT_EQ(loop.rig().diagnostics().saturated_ticks, 0);
  EXPECT_EQ(loop.diagnostics().saturated_ticks, 1);
}

// kd = 1e6 N·s/m against 4-40 g at 1 kHz: the loop goes unstable, the motor sits at its
// force limit almost every tick, and the loop reports it although the rig never clips.
TEST(ClosedLoop, ASaturatedMotorIsCountedWhereTheClampIsAndReported) {
  ControlParams unstable;
  unstable.coupling.pid.kd = 1e6;
  ClosedLoop loop(sim::RigParams{}, unstable, Condition::kHfop, {});
  loop.rig().place_handle(0, 1e-3, 0.0);
  for (int k = 0; k < 2000; ++k) loop.tick(kNoForce);
  const sim::Diagnostics d = loop.diagnostics();
  EXPECT_GT(d.saturated_ticks, 1900);
  EXPECT_EQ(loop.rig().diagnostics().saturated_ticks, 0);
  EXPECT_TRUE(d.saturated);
  EXPECT_FALSE(d.ok());
  EXPECT_NE(d.what.find("rig.saturation_limit = 0.9"), std::string::npos) << d.what;

  // The same loop at the default gains settles, and a few saturated ticks at the start
  // stay far below the limit.
  ClosedLoop normal(sim::RigParams{}, ControlParams{}, Condition::kHfop, {});
  normal.rig().place_handle(0, 1e-3, 0.0);
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(normal.tick(kNoForce));
  EXPECT_LT(normal.diagnostics().saturated_ticks, 200);
  EXPECT_TRUE(normal.diagnostics().ok());
}

TEST(ClosedLoop, SnapshotRestoreReplaysBitForBit) {
  ClosedLoop a(sim::RigParams{}, ControlParams{}, Condition::kHrp, {.seed = 4});
  auto forces = [](std::int64_t k) {
    const sim::RigInput in = test::wobbly_input(k);
    return in.finger_force;
  };
  for (std::int64_t k = 0; k < 1000; ++k) ASSERT_TRUE(a.tick(forces(k)));
  const ClosedLoop::State snap = a.state();
  for (std::int64_t k = 1000; k < 2000; ++k) ASSERT_TRUE(a.tick(forces(k)));
  const auto reference = test::state_bytes(a.rig().state());

  ClosedLoop b(sim::RigParams{}, ControlParams{}, Condition::kHrp, {.seed = 4});
  b.set_state(snap);
  for (std::int64_t k = 1000; k < 2000; ++k) ASSERT_TRUE(b.tick(forces(k)));
  EXPECT_EQ(test::state_bytes(b.rig().state()), reference);
}

}  // namespace
}  // namespace dyadsim::controllers
