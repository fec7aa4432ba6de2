#include "analysis/regress.h"

#include <gtest/gtest.h>

#include <sstream>

#include "experiment/experiment.h"
#include "analysis/summary_json.h"
#include "analysis/stats.h"
#include "sim/random.h"
#include "tests/scenario_fixture.h"

namespace dyadsim::analysis {
namespace {

using nlohmann::json;

// n draws of N(mean, sd), the same for the same index.
std::vector<json> sample(int n, double mean, double sd, std::uint32_t index) {
  sim::Stream s(sim::StreamKey{.seed = 5, .a = index, .purpose = sim::StreamPurpose::kTest});
  std::vector<json> v;
  for (int i = 0; i < n; ++i) v.push_back(s.normal(mean, sd));
  return v;
}

TEST(Regress, FigureTableHoldsEveryNumberBooleanAndFindingOfEachReplication) {
  const scenarios::Scenario sc = test::robot_fit_scenario();
  const auto s0 = to_json(experiment::reproduce(sc, {.jobs = 2, .replication = 0}).analysis.summary),
             s1 = to_json(experiment::reproduce(sc, {.jobs = 2, .replication = 1}).analysis.summary);
  const FigureTable t = figure_table({s0, s1});
  ASSERT_TRUE(t.count("/predictors/1C/accuracy"));
  EXPECT_EQ(t.at("/predictors/1C/accuracy")[1], s1["predictors"]["1C"]["accuracy"]);
  EXPECT_TRUE(t.count("/findings/tableI.1C.over90"));
  EXPECT_FALSE(t.count("/agents"));  // a label, not a figure
  for (const auto& [k, v] : t) EXPECT_EQ(v.size(), 2u) << k;
  // The baseline file reads back to the same table.
  std::ostringstream os;
  write_baseline(make_baseline(scenarios::to_yaml(sc), {{"replications", 2}}, t), os);
  EXPECT_EQ(baseline_figures(nlohmann::ordered_json::parse(os.str())), t);
  EXPECT_THROW(baseline_figures(nlohmann::ordered_json::parse("{\"figures\": {}}")), std::invalid_argument);
}

TEST(Regress, ExactReportsEveryChangedFigureWithOldAndNewValues) {
  const FigureTable old = {{"/a", {1.0, 2.0}}, {"/b", {json(nullptr), 3.0}}, {"/c", {1, 0}}};
  EXPECT_TRUE(compare_exact(old, old).same());
  FigureTable now = old;
  now["/a"][1] = std::nextafter(2.0, 3.0);  // one bit
  now.erase("/c");
  now["/d"] = {1.0, 1.0};
  const Comparison c = compare_exact(old, now);
  ASSERT_EQ(c.changes.size(), 3u);
  EXPECT_EQ(c.changes[0].figure, "/a");
  EXPECT_EQ(c.changes[0].old_value, "[1.0,2.0]");
  EXPECT_EQ(c.changes[1].figure, "/c");
  EXPECT_EQ(c.changes[1].new_value, "(absent)");
  EXPECT_EQ(c.changes[2].figure, "/d");
}

TEST(Regress, ToleranceIgnoresSeedToSeedSpreadAndReportsShiftsBeyondIt) {
  const FigureTable old = {{"/x", sample(20, 1.0, 0.1, 1)}, {"/y", sample(20, 5.0, 1.0, 2)}, {"/count", {7, 7, 7}}};
  // Other seeds, the same distributions: no change.
  const FigureTable other = {{"/x", sample(20, 1.0, 0.1, 3)}, {"/y", sample(20, 5.0, 1.0, 4)}, {"/count", {7, 7, 7}}};
  EXPECT_TRUE(compare_tolerance(old, other, 0.01).same());
  EXPECT_FALSE(compare_exact(old, other).same());
  // /x moved by 2 of its SDs, /count by one: both reported, /y not.
  FigureTable moved = other;
  moved["/x"] = sample(20, 1.2, 0.1, 3);
  moved["/count"] = {8, 8, 8};
  const Comparison c = compare_tolerance(old, moved, 0.01);
  ASSERT_EQ(c.changes.size(), 2u);
  EXPECT_EQ(c.changes[0].figure, "/count");
  EXPECT_EQ(c.changes[1].figure, "/x");
  EXPECT_LT(c.changes[1].p, 0.01);
}

TEST(Regress, ToleranceCutsAtTheBenjaminiHochbergStepUp) {
  // Four figures at alpha = 0.01 (cuts k·alpha/4 = 0.0025, 0.005, 0.0075, 0.01): two whose
  // Welch p lie in (0.0025, 0.005], two far from a change. Each alone would fail the
  // smallest cut, together the step-up at rank 2 reports both (Benjamini & Hochberg 1995).
  const std::vector<json> base = {0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0};
  const auto shifted = [&](double d) {
    std::vector<json> v;
    for (const json& x : base) v.push_back(x.get<double>() + d);
    return v;
  };
  const auto p_of = [&](double d) {
    std::vector<double> a, b;
    for (const json& x : base) a.push_back(x.get<double>()), b.push_back(x.get<double>() + d);
    return welch_t_test(a, b).p;
  };
  // The shift whose p is `target` (p falls as the shift grows): bisection.
  const auto shift_for = [&](double target) {
    double lo = 0.0, hi = 5.0;
    for (int i = 0; i < 100; ++i) ((p_of(0.5 * (lo + hi)) > target) ? lo : hi) = 0.5 * (lo + hi);
    return hi;
  };
  const double d1 = shift_for(0.0040), d2 = shift_for(0.0045);
  ASSERT_GT(p_of(d1), 0.0025);
  ASSERT_LE(p_of(d2), 0.005);
  const FigureTable old = {{"/a", base}, {"/b", base}, {"/c", base}, {"/d", base}};
  const FigureTable now = {{"/a", shifted(d1)}, {"/b", shifted(d2)}, {"/c", shifted(0.05)}, {"/d", shifted(-0.02)}};
  const Comparison c = compare_tolerance(old, now, 0.01);
  ASSERT_EQ(c.changes.size(), 2u);
  EXPECT_EQ(c.changes[0].figure, "/a");
  EXPECT_EQ(c.changes[1].figure, "/b");
  EXPECT_DOUBLE_EQ(c.threshold, p_of(d2));
}

TEST(Regress, DifferingKeysNamesTheScenarioKeysThatChanged) {
  scenarios::Scenario a, b;
  b.robot.force_threshold = 0.9;
  b.seed = 4;
  const auto keys = differing_keys(scenarios::to_yaml(a), scenarios::to_yaml(b));
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[0], "robot.force_threshold: 0.7 → 0.9");
  EXPECT_EQ(keys[1], "seed: 1 → 4");
}

}  // namespace
}  // namespace dyadsim::analysis
