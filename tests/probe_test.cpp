#include "controllers/probe.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "tests/tolerances.h"

namespace dyadsim::controllers {
namespace {

TEST(Probe, EffectiveMassMatchesParamsInEveryCondition) {
  for (Condition c : kAllConditions) {
    ProbeSpec s;
    s.condition = c;
    const ProbeResult r = run_probe(sim::RigParams{}, ControlParams{}, s);
    ASSERT_FALSE(r.diagnostics.diverged) << to_string(c);
    ASSERT_TRUE(r.effective_mass && r.expected_effective_mass);
    EXPECT_NEAR(*r.effective_mass, *r.expected_effective_mass,
                test::kEffectiveMassRelTol * *r.expected_effective_mass)
        << to_string(c);
    EXPECT_TRUE(r.stable) << to_string(c);
  }
}

TEST(Probe, ExpectedMassCountsTheObjectAndEveryHandleOfItsGroup) {
  const sim::RigParams rig;
  ProbeSpec s;
  s.condition = Condition::kHfop;
  const ProbeResult r = run_probe(rig, ControlParams{}, s);
  EXPECT_DOUBLE_EQ(*r.expected_effective_mass, rig.object.mass + 2 * rig.handle.effective_mass());
}

TEST(Probe, HfopOpposingForcesReportMismatchAndStiffness) {
  ProbeSpec s;
  s.condition = Condition::kHfop;
  s.force = 1.0;
  s.opposing = true;
  s.duration = 1.0;
  const ProbeResult r = run_probe(sim::RigParams{}, ControlParams{}, s);
  ASSERT_TRUE(r.max_handle_mismatch && r.coupling_stiffness && r.final_handle_mismatch);
  EXPECT_LT(*r.max_handle_mismatch, test::kHfopMismatch);
  EXPECT_LT(*r.final_handle_mismatch, *r.max_handle_mismatch);  // the integral closes the gap
  EXPECT_DOUBLE_EQ(*r.coupling_stiffness, 1.0 / *r.max_handle_mismatch);
  EXPECT_TRUE(r.stable);
  EXPECT_FALSE(r.effective_mass.has_value());
}

TEST(Probe, RampAndSweepRunStable) {
  for (ProbeSignal sig : {ProbeSignal::kRamp, ProbeSignal::kSweep}) {
    ProbeSpec s;
    s.condition = Condition::kHrp;
    s.signal = sig;
    s.duration = 1.0;
    s.sweep_end_hz = 100.0;
    const ProbeResult r = run_probe(sim::RigParams{}, ControlParams{}, s);
    EXPECT_TRUE(r.stable);
    EXPECT_FALSE(r.diagnostics.diverged);
    EXPECT_EQ(r.samples.size(), 1200u);
  }
}

TEST(Probe, CsvIsByteIdenticalForTheSameSpec) {
  ProbeSpec s;
  s.condition = Condition::kHrp;
  std::ostringstream a, b;
  write_probe_csv(run_probe(sim::RigParams{}, ControlParams{}, s), a);
  write_probe_csv(run_probe(sim::RigParams{}, ControlParams{}, s), b);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_THAT(a.str(), testing::StartsWith("time_s,h0_position_m,h0_velocity_m_s,h0_finger_force_N,h0_motor_torque_N_m,"));
}

TEST(Probe, BadSpecsAreRejectedByOption) {
  auto message = [](ProbeSpec s) {
    try {
      run_probe(sim::RigParams{}, ControlParams{}, s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  ProbeSpec s;
  s.handle = 2;  // ALONE has handles 0 and 1
  EXPECT_THAT(message(s), testing::HasSubstr("--handle"));
  s = {};
  s.opposing = true;
  EXPECT_THAT(message(s), testing::HasSubstr("--opposing"));
  s = {};
  s.duration = -1;
  EXPECT_THAT(message(s), testing::HasSubstr("--duration"));
  s = {};
  s.force = std::numeric_limits<double>::infinity();
  EXPECT_THAT(message(s), testing::HasSubstr("--force"));
}

}  // namespace
}  // namespace dyadsim::controllers
