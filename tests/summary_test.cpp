// The summary's figures on scored records built by hand, whose answers are counted here:
// performance, motion completion at 0.9 s, the crossing-to-completion margin, start times,
// dominance and conflicts in HRP, and which records are analysed.
#include "analysis/summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/stats.h"
#include "analysis/summary_json.h"
#include "scenarios/scenario.h"

namespace dyadsim::analysis {
namespace {

using controllers::Condition;
using scenarios::DecisionType;

struct Made {
  Condition c;
  DecisionType type;
  int leader;
  double start0, start1;  // s
  double crossing, completion;  // s
  double rms;  // m
  bool training = false;
};

ChoiceRecord record(const Made& m) {
  ChoiceRecord r;
  r.condition = m.c;
  r.decision_type = m.type;
  r.partners = m.c == Condition::kAlone || m.c == Condition::kRobotAlone ? 1 : 2;
  r.leader = m.leader;
  r.start_time = {m.start0, m.start1};
  r.first_crossing_time = m.crossing;
  r.completion_time = m.completion;
  r.rms = m.rms;
  r.training = m.training;
  return r;
}

// Four HFOP choices, one of them completed at 0.9 s exactly; seven HRP choices, four led
// by the human, two by the robot (both in OPPO, where the human led one), one unled; an
// ALONE and a ROBOT_ALONE choice; a training choice with the largest error.
std::vector<ChoiceRecord> records() {
  constexpr double n = kNaN;
  const std::vector<Made> made = {
      {Condition::kHfop, DecisionType::kSame, 0, 0.70, 0.80, 0.70, 0.90, 0.004},
      {Condition::kHfop, DecisionType::kOne, 0, 0.60, 0.90, 0.60, 1.20, 0.006},
      {Condition::kHfop, DecisionType::kOppo, 1, 0.85, 0.75, 0.75, n, 0.008},
      {Condition::kHfop, DecisionType::kSame, 0, 0.80, 0.82, 0.80, 0.95, 0.002},
      {Condition::kHrp, DecisionType::kSame, 0, 0.70, 0.90, 0.70, 1.00, 0.003},
      {Condition::kHrp, DecisionType::kOne, 0, 0.60, 0.80, 0.60, 1.00, 0.003},
      {Condition::kHrp, DecisionType::kOppo, 0, 0.65, 0.95, 0.65, 1.00, 0.005},
      {Condition::kHrp, DecisionType::kOne, 0, 0.72, 0.74, 0.72, 1.00, 0.003},
      {Condition::kHrp, DecisionType::kOppo, 1, 0.90, 0.70, 0.70, 1.00, 0.005},
      {Condition::kHrp, DecisionType::kOppo, 1, 0.95, 0.75, 0.75, 1.00, 0.005},
      {Condition::kHrp, DecisionType::kSame, -1, n, n, n, n, 0.010},
      {Condition::kAlone, DecisionType::kSame, -1, 0.70, n, 0.70, 1.00, 0.001},
      {Condition::kRobotAlone, DecisionType::kSame, -1, 0.75, n, 0.75, 1.00, 0.002},
      {Condition::kHfop, DecisionType::kSame, 0, 0.70, 0.80, 0.70, 0.80, 0.050, true},
  };
  std::vector<ChoiceRecord> v;
  for (const Made& m : made) v.push_back(record(m));
  return v;
}

TEST(Summary, FiguresOfHandBuiltRecordsAreTheirCounts) {
  const scenarios::Scenario sc;  // predictor_time 0.9 s, training excluded
  std::vector<ChoiceRecord> v = records();
  const Analysis a = analyse(v, sc);
  const auto s = to_json(a.summary);

  EXPECT_EQ(s["choices_analysed"], 13);  // the training choice is not analysed
  EXPECT_EQ(a.rms_max, 0.010);           // ... nor is its error the largest
  EXPECT_TRUE(std::isnan(v.back().performance)) << "training records are not scored";

  // Completed at 0.9 s: the one at 0.9 s exactly (the boundary counts), of four.
  EXPECT_EQ(s["motions_completed_at_0_9s_fraction"], 0.25);
  const auto& m = s["crossing_to_completion_s"];
  EXPECT_EQ(m["n"], 3);
  EXPECT_EQ(m["min"].get<double>(), 0.95 - 0.80);
  EXPECT_DOUBLE_EQ(m["mean"].get<double>(), ((0.90 - 0.70) + (1.20 - 0.60) + (0.95 - 0.80)) / 3);

  // Performance 1 − rms / 10 mm.
  EXPECT_EQ(s["performance"]["HFOP"]["SAME"]["n"], 2);
  EXPECT_DOUBLE_EQ(s["performance"]["HFOP"]["SAME"]["mean"].get<double>(), 1.0 - 0.5 * (0.004 + 0.002) / 0.010);
  EXPECT_DOUBLE_EQ(s["performance"]["HRP"]["OPPO"]["mean"].get<double>(), 1.0 - 0.005 / 0.010);
  EXPECT_EQ(s["performance"]["HRP"]["ALL"]["n"], 7);
  EXPECT_DOUBLE_EQ(s["performance"]["ALONE"]["SAME"]["mean"].get<double>(), 0.9);

  // Starting times: leaders and followers, paired, of the led choices.
  const auto& hf = s["start_times"]["HFOP"];
  EXPECT_EQ(hf["n_leader"], 4);
  EXPECT_DOUBLE_EQ(hf["leader_mean_s"].get<double>(), (0.70 + 0.60 + 0.75 + 0.80) / 4);
  EXPECT_DOUBLE_EQ(hf["follower_mean_s"].get<double>(), (0.80 + 0.90 + 0.85 + 0.82) / 4);
  const std::vector<double> lead = {0.70, 0.60, 0.65, 0.72, 0.70, 0.75}, follow = {0.90, 0.80, 0.95, 0.74, 0.90, 0.95};
  EXPECT_EQ(s["start_times"]["HRP"]["p"].get<double>(), paired_t_test(lead, follow).p);

  // Dominance: the human led 4 of the 6 led HRP choices; the robot won 2 of 3 conflicts.
  const auto& d = s["dominance"];
  EXPECT_EQ(d["n"], 6);
  EXPECT_DOUBLE_EQ(d["human_lead_fraction"].get<double>(), 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(d["robot_lead_fraction"].get<double>(), 2.0 / 6.0);
  EXPECT_EQ(d["p"].get<double>(), binomial_test(4, 6, 0.5).p);
  EXPECT_EQ(d["conflicts"], 3);
  EXPECT_DOUBLE_EQ(d["conflicts_won_by_robot_fraction"].get<double>(), 2.0 / 3.0);

  // The typed members are the file's figures.
  EXPECT_EQ(a.summary.completed_at_predictor_time_fraction, 0.25);
  EXPECT_EQ(a.summary.performance_of(Condition::kHrp).all.n, 7);
  EXPECT_EQ(a.summary.test("starts.HRP.leader-follower")->p, paired_t_test(lead, follow).p);
}

// The test ids, in summary.json's order: a calibration target or a finding names one of
// them, so a change here is deliberate (and scenarios/calibration/targets.yaml follows).
TEST(Summary, TestIdsAreUniqueAndStable) {
  const std::vector<std::string> expected = {
      "tableII.HFOP.SAME-ONE",    "tableII.HFOP.SAME-OPPO",   "tableII.HFOP.ONE-OPPO",    "tableII.HRP.SAME-ONE",
      "tableII.HRP.SAME-OPPO",    "tableII.HRP.ONE-OPPO",     "tableII.ALONE.SAME-ONE",   "tableII.ALONE.SAME-OPPO",
      "tableII.ALONE.ONE-OPPO",   "tableIII.SAME.ALONE-HFOP", "tableIII.SAME.HRP-HFOP",   "tableIII.SAME.ALONE-HRP",
      "tableIII.ONE.ALONE-HFOP",  "tableIII.ONE.HRP-HFOP",    "tableIII.ONE.ALONE-HRP",   "tableIII.OPPO.ALONE-HFOP",
      "tableIII.OPPO.HRP-HFOP",   "tableIII.OPPO.ALONE-HRP",  "robot_alone.HFOP",         "robot_alone.ALONE",
      "starts.HFOP.leader-follower", "starts.HRP.leader-follower"};
  EXPECT_EQ(test_ids(), expected);
  std::vector<std::string> sorted = test_ids();
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());

  // An analysis carries them, each test its own cells.
  std::vector<ChoiceRecord> v = records();
  const RunSummary s = analyse(v, scenarios::Scenario{}).summary;
  std::vector<std::string> made;
  for (const TestResult& t : s.t_tests) made.push_back(t.id);
  for (const TestResult& t : s.start_times) made.push_back(t.id);
  EXPECT_EQ(made, expected);
  EXPECT_EQ(s.test("tableIII.ONE.HRP-HFOP")->a, "HRP/ONE");
  EXPECT_EQ(s.test("tableIII.ONE.HRP-HFOP")->b, "HFOP/ONE");
  EXPECT_EQ(s.test("robot_alone.ALONE")->a, "ROBOT_ALONE");
  EXPECT_EQ(s.test("no.such.test"), nullptr);
}

// One serialisation: reading summary.json back gives the same file, NaN figures included.
TEST(Summary, JsonRoundTripsExactly) {
  std::vector<ChoiceRecord> v = records();
  RunSummary s = analyse(v, scenarios::Scenario{}).summary;
  const std::string once = to_json(s).dump(2);
  EXPECT_NE(once.find("null"), std::string::npos) << "the hand-built records leave some figures undefined";
  EXPECT_EQ(to_json(to_summary(nlohmann::ordered_json::parse(once))).dump(2), once);
  s.run = RunInfo{{{"d0_HFOP", 3.25, "blew up"}}, "model", 4, RobotFit{}};
  s.run->robot_fit->body_stiffness_N_m = 123.5;
  const std::string with_run = to_json(s).dump(2);
  EXPECT_EQ(to_json(to_summary(nlohmann::ordered_json::parse(with_run))).dump(2), with_run);
  s.run->robot_fit.reset();
  EXPECT_EQ(to_json(s)["robot_fit"], nullptr);
  // A missing key is named.
  auto j = nlohmann::ordered_json::parse(once);
  j["dominance"].erase("conflicts");
  try {
    (void)to_summary(j);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "summary.json: missing key /dominance/conflicts");
  }
}

}  // namespace
}  // namespace dyadsim::analysis
