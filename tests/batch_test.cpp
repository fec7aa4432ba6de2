#include "analysis/batch.h"

#include <gtest/gtest.h>

#include "analysis/experiment.h"
#include "tests/scenario_fixture.h"

namespace dyadsim::analysis {
namespace {

TEST(Batch, AggregateGivesEachFiguresDistributionAndEachFindingsFraction) {
  std::vector<ReplicationResult> reps(4);
  for (int i = 0; i < 4; ++i) {
    reps[i].summary = {{"a", {{"b", i}}}, {"list", {1.0, 2.0 * i}}, {"text", "x"}};
    reps[i].findings = {{"f", "S", "said", "p", "s", i % 2 == 0}};
  }
  const auto a = aggregate(reps);
  EXPECT_EQ(a["replications"], 4);
  EXPECT_DOUBLE_EQ(a["figures"]["/a/b"]["mean"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(a["figures"]["/a/b"]["min"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(a["figures"]["/a/b"]["max"].get<double>(), 3.0);
  EXPECT_EQ(a["figures"]["/list/1"]["n"], 4);
  EXPECT_FALSE(a["figures"].contains("/text"));
  EXPECT_DOUBLE_EQ(a["findings"][0]["fraction_reproduced"].get<double>(), 0.5);
}

TEST(Batch, ReplicationsDifferAndEachIsReproducible) {
  scenarios::Scenario sc = test::short_scenario();
  sc.protocol.dyads = 1;
  sc.protocol.robot_alone_trials = 1;
  const Reproduction r0 = reproduce(sc, false, 2, true, 0), r0b = reproduce(sc, false, 1, true, 0);
  const Reproduction r1 = reproduce(sc, false, 2, true, 1);
  EXPECT_EQ(r0.analysis.summary.dump(), r0b.analysis.summary.dump());
  EXPECT_NE(r0.analysis.summary.dump(), r1.analysis.summary.dump());
  EXPECT_EQ(r1.analysis.summary["replication"], 1);
}

TEST(Batch, ReusedHumanTrialsGiveTheSameResultAsRecomputingForRobotKeys) {
  scenarios::Scenario base = test::short_scenario();
  base.protocol.dyads = 1;
  base.protocol.robot_alone_trials = 1;
  scenarios::Scenario cell = base;
  scenarios::apply_override(cell, "robot.force_threshold_N=0.4");
  scenarios::apply_override(cell, "robot.movement_time_s=0.8");  // changes the fit's onset offset too
  const HumanPhase shared = human_phase(base, false, 2, true, 3);
  const Reproduction reused = complete(shared, cell, 2);
  const Reproduction fresh = reproduce(cell, false, 2, true, 3);
  EXPECT_EQ(reused.analysis.summary.dump(), fresh.analysis.summary.dump());
  EXPECT_EQ(scenarios::to_yaml(reused.scenario), scenarios::to_yaml(fresh.scenario));
}

}  // namespace
}  // namespace dyadsim::analysis
