#include "experiment/batch.h"

#include <gtest/gtest.h>

#include <sstream>

#include "experiment/experiment.h"
#include "analysis/summary_json.h"
#include "scenarios/agent_factory.h"
#include "tests/scenario_fixture.h"

namespace dyadsim::experiment {
namespace {

TEST(Batch, AggregateGivesEachFiguresDistributionAndEachFindingsFraction) {
  std::vector<ReplicationResult> reps(4);
  for (int i = 0; i < 4; ++i) {
    reps[i].summary.rms_max_m = i;
    reps[i].summary.first_crossing_vs_threshold = {{1.0, 2.0 * i, analysis::kNaN}};
    reps[i].summary.t_tests = {{"x.y", "A", "B"}};
    reps[i].findings = {{"f", "S", "said", "p", "s", i % 2 == 0}};
  }
  const auto a = aggregate(reps);
  EXPECT_EQ(a["replications"], 4);
  EXPECT_DOUBLE_EQ(a["figures"]["/rms_max_m"]["mean"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(a["figures"]["/rms_max_m"]["min"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(a["figures"]["/rms_max_m"]["max"].get<double>(), 3.0);
  EXPECT_EQ(a["figures"]["/first_crossing_vs_threshold/0/accuracy"]["n"], 4);
  EXPECT_FALSE(a["figures"].contains("/first_crossing_vs_threshold/0/mean_time_s"));  // undefined in all
  EXPECT_FALSE(a["figures"].contains("/t_tests/0/id"));                               // a label
  EXPECT_DOUBLE_EQ(a["findings"][0]["fraction_reproduced"].get<double>(), 0.5);
}

TEST(Batch, ReplicationsCsvHasARowPerReplicationAndFigureOrFinding) {
  std::vector<ReplicationResult> reps(2);
  for (int i = 0; i < 2; ++i) {
    reps[i].summary.rms_max_m = 0.5 + i;
    reps[i].findings = {{"tableII.HFOP.SAME-OPPO", "S", "said", "p", "s", i == 1}};
  }
  reps[0].summary.run = analysis::RunInfo{.replication = 0};  // as a batch's replications have
  reps[1].summary.run = analysis::RunInfo{.replication = 7};
  std::ostringstream csv;
  write_replications_csv(reps, csv);
  const std::string s = csv.str();
  EXPECT_TRUE(s.starts_with("replication,kind,id,value\n")) << s;
  EXPECT_NE(s.find("\n0,figure,/rms_max_m,0.5\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\n7,figure,/rms_max_m,1.5\n"), std::string::npos) << s;  // the summary's replication
  EXPECT_NE(s.find("\n0,figure,/predictors/1C/accuracy,NA\n"), std::string::npos) << s;  // undefined: NA
  EXPECT_NE(s.find("\n0,finding,tableII.HFOP.SAME-OPPO,0\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\n7,finding,tableII.HFOP.SAME-OPPO,1\n"), std::string::npos) << s;
  // Every replication has the same rows: the same figures, undefined or not.
  const auto rows_of = [&](const std::string& rep) {
    size_t n = 0;
    for (size_t at = s.find("\n" + rep + ","); at != std::string::npos; at = s.find("\n" + rep + ",", at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(rows_of("0"), rows_of("7"));
  EXPECT_GT(rows_of("0"), 20u);
}

TEST(Batch, ReplicationsDifferAndEachIsReproducible) {
  const scenarios::Scenario sc = test::robot_fit_scenario();
  const Reproduction r0 = reproduce(sc, {.jobs = 2}), r0b = reproduce(sc, {.jobs = 1});
  const Reproduction r1 = reproduce(sc, {.jobs = 2, .replication = 1});
  EXPECT_EQ(to_json(r0.analysis.summary).dump(), to_json(r0b.analysis.summary).dump());
  EXPECT_NE(to_json(r0.analysis.summary).dump(), to_json(r1.analysis.summary).dump());
  EXPECT_EQ(r1.analysis.summary.run->replication, 1);
}

TEST(Batch, ReusedHumanTrialsGiveTheSameResultAsRecomputingForRobotKeys) {
  const scenarios::Scenario base = test::robot_fit_scenario();
  scenarios::Scenario cell = base;
  scenarios::apply_override(cell, "robot.force_threshold=0.4");
  scenarios::apply_override(cell, "robot.hold_time=0.3");
  const HumanPhase shared = human_phase(base, {.jobs = 2, .replication = 3});
  const Reproduction reused = complete(shared, cell, 2);
  const Reproduction fresh = reproduce(cell, {.jobs = 2, .replication = 3});
  EXPECT_EQ(to_json(reused.analysis.summary).dump(), to_json(fresh.analysis.summary).dump());
  EXPECT_EQ(scenarios::to_yaml(reused.scenario), scenarios::to_yaml(fresh.scenario));
}

TEST(Batch, SkippingTheTrainingTrialsChangesNoResult) {
  scenarios::Scenario skip = test::short_scenario();
  skip.protocol.dyads = 1;
  scenarios::Scenario all = skip;
  all.analysis.include_training = true;
  const auto agents = scenarios::make_agents(skip, scenarios::AgentKind::kModel);
  Experiment everything = run_experiment(all, agents, 2, 0, {controllers::Condition::kHfop, controllers::Condition::kAlone});
  Experiment skipped = run_experiment(skip, agents, 2, 0, {controllers::Condition::kHfop, controllers::Condition::kAlone});
  EXPECT_EQ(everything.trials, 2 * skipped.trials);  // trials_per_condition = 2: one training, one analysed
  std::erase_if(everything.records, [](const ChoiceRecord& r) { return r.training; });
  ASSERT_FALSE(skipped.records.empty());
  const Analysis a = analyse(everything.records, skip), b = analyse(skipped.records, skip);
  EXPECT_EQ(to_json(a.summary).dump(), to_json(b.summary).dump());
  EXPECT_EQ(b.summary.choices_recorded.hfop, 2 * 3);  // the protocol's count, training included
}

}  // namespace
}  // namespace dyadsim::experiment
