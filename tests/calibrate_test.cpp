#include "experiment/calibrate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiment/experiment.h"
#include "scenarios/agent_factory.h"
#include "tests/scenario_fixture.h"
#include "tests/test_errors.h"

#include <filesystem>
#include <fstream>

namespace dyadsim::experiment {
namespace {

using analysis::RunSummary;

using test::write_temp;

std::string load_error(const std::string& text) {
  try {
    // A file per test: ctest -j runs this file's tests in parallel processes.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    load_calibration_spec(write_temp("dyadsim_cal_test_" + test + ".yaml", text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Calibration, ShippedTargetsLoad) {
  const CalibrationSpec s = load_calibration_spec(DYADSIM_SOURCE_DIR "/scenarios/calibration/targets.yaml");
  EXPECT_GE(s.targets.size(), 4u);
  EXPECT_GE(s.parameters.size(), 3u);
  EXPECT_EQ(s.conditions.size(), 4u);  // with the robot partner: HRP and the robot alone
}

TEST(Calibration, BadTargetsFilesAreRejectedByKey) {
  const std::string ok_target = "targets: [{summary: /predictors/1C/accuracy, value: 0.94}]\n";
  EXPECT_THAT(load_error(ok_target + "parameters: [{key: humans.start_mean.mean, step: 0.1}]\nextra: 1\n"),
              testing::HasSubstr("unknown key 'extra'"));
  EXPECT_THAT(load_error(ok_target + "parameters: [{key: humans.start_mean.maen, step: 0.1}]\n"),
              testing::HasSubstr("unknown scenario key 'humans.start_mean.maen'"));
  EXPECT_THAT(load_error(ok_target + "parameters: [{key: robot.lead_s, step: 0.1}]\n"),
              testing::HasSubstr("parameters: robot.lead_s: renamed to robot.lead"));
  EXPECT_THAT(load_error(ok_target + "parameters: [{key: humans.start_mean.mean, step: -1}]\n"),
              testing::HasSubstr("step = -1"));
  EXPECT_THAT(load_error(ok_target + "parameters: [{key: humans.start_mean.mean, step: 0.1}]\nconditions: [HFP]\n"),
              testing::HasSubstr("unknown condition 'HFP'"));
  EXPECT_THAT(load_error("targets: []\nparameters: []\n"), testing::HasSubstr("at least one target"));
  EXPECT_THAT(load_error(ok_target + "parameters: [{key: humans.start_mean.mean, step: 0.1}]\nconditions: [HFOP, HRP]\n"),
              testing::HasSubstr("HRP and ROBOT_ALONE need HFOP and ALONE too"));
  EXPECT_THAT(load_error(ok_target + "parameters: [{key: humans.start_mean.mean, step: 0.1}]\nreplications: 0\n"),
              testing::HasSubstr("replications = 0"));
  EXPECT_THAT(load_error("targets: [{test: tableII.HFOP.SAME-OPPO, value: 4, at_least: 4}]\n"
                         "parameters: [{key: humans.start_mean.mean, step: 0.1}]\n"),
              testing::HasSubstr("targets[tableII.HFOP.SAME-OPPO/t]: needs exactly one of value, at_least, at_most"));
}

// A target names a test by id, never by its place in summary.json's t_tests.
TEST(Calibration, TargetsNameTestsByIdNotByIndex) {
  const std::string params = "parameters: [{key: humans.start_mean.mean, step: 0.1}]\n";
  EXPECT_THAT(load_error("targets: [{summary: /t_tests/9/t, at_least: 4}]\n" + params),
              testing::HasSubstr("targets[].summary = '/t_tests/9/t': an array index"));
  EXPECT_THAT(load_error("targets: [{test: tableII.HFOP.SAME-OPO, at_least: 4}]\n" + params),
              testing::HasSubstr("targets[].test = 'tableII.HFOP.SAME-OPO': unknown test id (known: tableII.HFOP.SAME-ONE,"));
  EXPECT_THAT(load_error("targets: [{test: tableII.HFOP.SAME-OPPO, stat: q, at_least: 4}]\n" + params),
              testing::HasSubstr("targets[tableII.HFOP.SAME-OPPO].stat = 'q': expected mean_a"));
  EXPECT_THAT(load_error("targets: [{test: tableII.HFOP.SAME-OPPO, summary: /rms_max_m, at_least: 4}]\n" + params),
              testing::HasSubstr("needs exactly one of test, summary"));
  EXPECT_THAT(load_error("targets: [{summary: /predictors/1C/no_such_figure, value: 1}]\n" + params),
              testing::HasSubstr("targets[].summary = '/predictors/1C/no_such_figure': no such figure in summary.json"));
  // Every shipped target names a known figure (the loader checks), and none an index.
  const CalibrationSpec shipped = load_calibration_spec(DYADSIM_SOURCE_DIR "/scenarios/calibration/targets.yaml");
  int by_id = 0;
  for (const CalibrationTarget& t : shipped.targets) by_id += !t.test.empty();
  EXPECT_EQ(by_id, 19);

  // By id, a target reads that test's statistic in an analysis.
  const scenarios::Scenario sc = test::short_scenario();
  Experiment e = run_experiment(sc, scenarios::make_agents(sc), 2, 0, {controllers::Condition::kHfop});
  const RunSummary s = analyse(e.records, sc).summary;
  CalibrationTarget t;
  t.test = "tableII.HFOP.SAME-OPPO";
  EXPECT_EQ(t.read(s), s.test("tableII.HFOP.SAME-OPPO")->t);
  t.stat = "p_welch";
  EXPECT_EQ(t.read(s), s.test("tableII.HFOP.SAME-OPPO")->p_welch);
  EXPECT_EQ(t.figure(), "tableII.HFOP.SAME-OPPO/p_welch");
}

TEST(Calibration, AOneSidedTargetCostsNothingBeyondItsBound) {
  const std::string params = "parameters: [{key: humans.start_mean.mean, step: 0.1}]\n";
  const CalibrationSpec s = load_calibration_spec(write_temp(
      "dyadsim_cal_bounds.yaml", "targets: [{test: tableII.HFOP.SAME-OPPO, at_least: 4, scale: 2},"
                                 " {test: starts.HFOP.leader-follower, at_most: -4, scale: 2},"
                                 " {summary: /rms_max_m, value: 4, scale: 2}]\n" + params));
  ASSERT_EQ(s.targets.size(), 3u);
  const CalibrationTarget &at_least = s.targets[0], &at_most = s.targets[1], &value = s.targets[2];
  EXPECT_EQ(at_least.deviation(9.0), 0.0);
  EXPECT_EQ(at_least.deviation(3.0), -0.5);
  EXPECT_EQ(at_most.deviation(-9.0), 0.0);
  EXPECT_EQ(at_most.deviation(-3.0), 0.5);
  EXPECT_EQ(value.deviation(9.0), 2.5);  // two-sided
  EXPECT_EQ(value.deviation(3.0), -0.5);
}

// A one-dyad protocol and a one-target, one-parameter search of `evaluations` steps.
scenarios::Scenario one_dyad() {
  scenarios::Scenario sc = test::short_scenario();
  sc.protocol.dyads = 1;
  return sc;
}
CalibrationSpec crossing_time_search(int evaluations) {
  CalibrationSpec spec;
  spec.targets = {{"/predictors/1C/mean_time_s", 0.9, 0.05, 1.0}};
  spec.parameters = {{"humans.start_mean.mean", 0.1}};
  spec.evaluations = evaluations;
  return spec;
}

TEST(Calibration, SearchIsDeterministicAndNeverWorsensTheBest) {
  const scenarios::Scenario sc = one_dyad();
  const CalibrationSpec spec = crossing_time_search(3);
  const CalibrationResult a = calibrate(sc, spec, 2), b = calibrate(sc, spec, 1);
  ASSERT_EQ(a.steps.size(), 3u);
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].loss, b.steps[i].loss) << i;
    EXPECT_LE(a.best_loss, a.steps[i].loss);
  }
  EXPECT_EQ(scenarios::to_yaml(a.best), scenarios::to_yaml(b.best));
}

TEST(Calibration, ATargetThatNamesNoFigureIsAnError) {
  EXPECT_THAT(load_error("targets: [{summary: predictors, value: 1}]\nparameters: [{key: humans.start_mean.mean, step: 0.1}]\n"),
              testing::HasSubstr("targets[].summary = 'predictors': expected a JSON pointer"));
  CalibrationSpec spec = crossing_time_search(1);
  spec.targets[0].summary = "/predictors/1C/no_such_figure";
  spec.conditions = {controllers::Condition::kHfop};
  try {
    calibrate(one_dyad(), spec, 2);
    ADD_FAILURE() << "a NaN loss, silently";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("calibration target '/predictors/1C/no_such_figure': no such figure in summary.json"));
  }
}

TEST(Calibration, ATargetIsTheMeanOverTheReplications) {
  const scenarios::Scenario sc = one_dyad();
  CalibrationSpec spec = crossing_time_search(1);
  spec.replications = 2;
  double sum = 0.0;
  for (int r = 0; r < 2; ++r) {
    Experiment e = run_experiment(sc, scenarios::make_agents(sc), 2, r, spec.conditions);
    sum += analyse(e.records, sc).summary.first_crossing.mean_time_s;
  }
  const CalibrationResult c = calibrate(sc, spec, 2);
  ASSERT_EQ(c.steps.size(), 1u);
  EXPECT_DOUBLE_EQ(c.steps[0].simulated[0], sum / 2);
}

// With the robot conditions, an evaluation is the replication `reproduce` runs: the robot
// is fitted from the candidate's own HFOP humans.
TEST(Calibration, WithTheRobotConditionsAnEvaluationIsAWholeReproduction) {
  const scenarios::Scenario sc = test::robot_fit_scenario();
  CalibrationSpec spec = crossing_time_search(1);
  spec.targets[0] = CalibrationTarget{.summary = "/dominance/human_lead_fraction", .value = 0.66};
  spec.conditions = {controllers::Condition::kHfop, controllers::Condition::kAlone, controllers::Condition::kHrp,
                     controllers::Condition::kRobotAlone};
  const CalibrationResult c = calibrate(sc, spec, 2);
  ASSERT_EQ(c.steps.size(), 1u);
  EXPECT_DOUBLE_EQ(c.steps[0].simulated[0], reproduce(sc, {.jobs = 2}).analysis.summary.dominance.human_lead_fraction);
}

}  // namespace
}  // namespace dyadsim::experiment
