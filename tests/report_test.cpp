// The paper's 28 findings, each judged on a summary built by hand: one where it just holds
// and one where it just does not, one step (one ulp) across its threshold, with every
// other finding left holding.
#include "analysis/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dyadsim::analysis {
namespace {

using nlohmann::ordered_json;

double below(double x) { return std::nextafter(x, -1.0); }
double above(double x) { return std::nextafter(x, 2.0); }

// The paper's relations (Tables II and III, robot alone): a REL b at the stated level.
struct Relation {
  std::string section, a, b;
  char rel;
  double level;
};
const std::vector<Relation>& relations() {
  static const std::vector<Relation> r = {
      {"Table II", "HFOP/SAME", "HFOP/ONE", '~', 0.05},   {"Table II", "HFOP/SAME", "HFOP/OPPO", '>', 0.005},
      {"Table II", "HFOP/ONE", "HFOP/OPPO", '>', 0.005},  {"Table II", "HRP/SAME", "HRP/ONE", '<', 0.05},
      {"Table II", "HRP/SAME", "HRP/OPPO", '~', 0.05},    {"Table II", "HRP/ONE", "HRP/OPPO", '>', 0.005},
      {"Table II", "ALONE/SAME", "ALONE/ONE", '~', 0.05}, {"Table II", "ALONE/SAME", "ALONE/OPPO", '~', 0.05},
      {"Table II", "ALONE/ONE", "ALONE/OPPO", '~', 0.05},
      {"Table III", "ALONE/SAME", "HFOP/SAME", '>', 0.005}, {"Table III", "HRP/SAME", "HFOP/SAME", '>', 0.005},
      {"Table III", "ALONE/ONE", "HFOP/ONE", '>', 0.005},   {"Table III", "HRP/ONE", "HFOP/ONE", '>', 0.005},
      {"Table III", "ALONE/OPPO", "HFOP/OPPO", '>', 0.005}, {"Table III", "HRP/OPPO", "HFOP/OPPO", '>', 0.005},
      {"Table III", "ALONE/SAME", "HRP/SAME", '~', 0.05},   {"Table III", "ALONE/ONE", "HRP/ONE", '<', 0.005},
      {"Table III", "ALONE/OPPO", "HRP/OPPO", '>', 0.05},
      {"Robot alone", "ROBOT_ALONE", "HFOP", '>', 0.001},   {"Robot alone", "ROBOT_ALONE", "ALONE", '<', 0.001}};
  return r;
}

std::string id_of(const Relation& r) { return r.section + ": " + r.a + " " + r.rel + " " + r.b; }

// A t-test entry where the relation just holds: p one ulp inside its level ('~': p at
// 0.05 exactly), the means ordered as the relation says.
ordered_json holding_test(const Relation& r) {
  const double p = r.rel == '~' ? 0.05 : below(r.level);
  const double mean_b = 0.5, mean_a = r.rel == '<' ? 0.4 : 0.6;
  return {{"a", r.a}, {"b", r.b}, {"mean_a", mean_a}, {"mean_b", mean_b}, {"p", p}, {"marks", ""}};
}

// A summary on which all 28 findings hold, each at its threshold.
ordered_json holding_summary() {
  ordered_json s;
  // Every other predictor one ulp behind 1C.
  for (const char* k : {"XT", "XM", "VT", "VM", "FM", "SRMS"}) s["predictors"][k]["accuracy"] = below(0.95);
  s["predictors"]["1C"] = {{"accuracy", 0.95}, {"mean_time_s", 0.9}};
  s["motions_completed_at_0_9s_fraction"] = 0.10;
  s["crossing_to_completion_s"] = {{"min", 0.1}, {"mean", 0.2}};
  s["t_tests"] = ordered_json::array();
  for (const Relation& r : relations()) s["t_tests"].push_back(holding_test(r));
  for (const char* c : {"HFOP", "HRP"})
    s["start_times"][c] = {{"leader_mean_s", 0.7}, {"follower_mean_s", 0.8}, {"p", below(0.001)}};
  s["dominance"] = {{"human_lead_fraction", above(0.5)}, {"p", below(0.005)}};
  s["choices_recorded"] = {{"HFOP", 0}, {"HRP", 0}, {"ALONE", 0}, {"ROBOT_ALONE", 0}};
  s["choices_analysed"] = 0;
  return s;
}

std::map<std::string, bool> judged(const ordered_json& s) {
  std::map<std::string, bool> m;
  for (const FindingCheck& f : check_findings(s)) m[f.id] = f.reproduced;
  return m;
}

ordered_json& test_of(ordered_json& s, const Relation& r) {
  for (ordered_json& t : s["t_tests"])
    if (t["a"] == r.a && t["b"] == r.b) return t;
  throw std::logic_error("no test " + r.a + " vs " + r.b);
}

// One step across a finding's threshold: the finding `id` must then fail, alone.
struct Flip {
  std::string id, what;
  std::function<void(ordered_json&)> edit;
};

std::vector<Flip> flips() {
  std::vector<Flip> f = {
      {"table1.1C-best", "a predictor as accurate as 1C", [](ordered_json& s) { s["predictors"]["XT"]["accuracy"] = 0.95; }},
      {"table1.1C-90", "1C at 90 % exactly",
       [](ordered_json& s) {
         s["predictors"]["1C"]["accuracy"] = 0.9;
         for (const char* k : {"XT", "XM", "VT", "VM", "FM", "SRMS"}) s["predictors"][k]["accuracy"] = 0.5;
       }},
      {"table1.1C-time", "1C's mean time one ulp over 0.9 s", [](ordered_json& s) { s["predictors"]["1C"]["mean_time_s"] = above(0.9); }},
      {"motions-0.9", "one ulp over 10 % complete", [](ordered_json& s) { s["motions_completed_at_0_9s_fraction"] = above(0.10); }},
      {"crossing-margin", "margin one ulp under 0.1 s", [](ordered_json& s) { s["crossing_to_completion_s"]["min"] = below(0.1); }},
      {"dominance", "p at 0.005", [](ordered_json& s) { s["dominance"]["p"] = 0.005; }},
      {"dominance", "human leads half exactly", [](ordered_json& s) { s["dominance"]["human_lead_fraction"] = 0.5; }},
  };
  for (const char* c : {"HFOP", "HRP"}) {
    const std::string id = std::string("start.") + c;
    f.push_back({id, "p at 0.001", [c](ordered_json& s) { s["start_times"][c]["p"] = 0.001; }});
    f.push_back({id, "leader as late as follower", [c](ordered_json& s) { s["start_times"][c]["leader_mean_s"] = 0.8; }});
  }
  for (const Relation& r : relations()) {
    if (r.rel == '~') {
      f.push_back({id_of(r), "p one ulp under 0.05", [r](ordered_json& s) { test_of(s, r)["p"] = below(0.05); }});
    } else {
      f.push_back({id_of(r), "p at the level", [r](ordered_json& s) { test_of(s, r)["p"] = r.level; }});
      f.push_back({id_of(r), "the means the other way round", [r](ordered_json& s) {
                     ordered_json& t = test_of(s, r);
                     std::swap(t["mean_a"], t["mean_b"]);
                   }});
    }
  }
  return f;
}

TEST(Findings, All28HoldOnASummaryAtEveryThreshold) {
  const std::map<std::string, bool> m = judged(holding_summary());
  EXPECT_EQ(m.size(), 28u);
  for (const auto& [id, ok] : m) EXPECT_TRUE(ok) << id;
  for (const Relation& r : relations()) EXPECT_TRUE(m.count(id_of(r))) << id_of(r);
  // The simulated column names the relation found: '~' at p = 0.05 exactly.
  for (const FindingCheck& f : check_findings(holding_summary()))
    for (const Relation& r : relations())
      if (f.id == id_of(r)) EXPECT_EQ(f.simulated.substr(0, 1), std::string(1, r.rel)) << f.id << ": " << f.simulated;
}

TEST(Findings, EachFailsAloneOneStepAcrossItsThreshold) {
  std::map<std::string, int> flipped;
  for (const Flip& f : flips()) {
    ordered_json s = holding_summary();
    f.edit(s);
    const std::map<std::string, bool> m = judged(s);
    ASSERT_TRUE(m.count(f.id)) << f.id;
    EXPECT_FALSE(m.at(f.id)) << f.id << ": " << f.what;
    for (const auto& [id, ok] : m)
      if (id != f.id) EXPECT_TRUE(ok) << id << " changed when " << f.id << ": " << f.what;
    ++flipped[f.id];
  }
  EXPECT_EQ(flipped.size(), 28u);  // every finding has its failing case
}

}  // namespace
}  // namespace dyadsim::analysis
