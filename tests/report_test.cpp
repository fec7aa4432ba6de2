// The paper's 28 findings, each judged on a summary built by hand: one where it just holds
// and one where it just does not, one step (one ulp) across its threshold, with every
// other finding left holding. The relations are restated here, apart from analysis/paper.h,
// so that a mistake in the paper's table shows.
#include "analysis/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/paper.h"

namespace dyadsim::analysis {
namespace {

using controllers::Condition;

double below(double x) { return std::nextafter(x, -1.0); }
double above(double x) { return std::nextafter(x, 2.0); }

// The paper's relations (Tables II and III, robot alone): a REL b at the stated level.
struct Relation {
  std::string id, a, b;
  char rel;
  double level;
};
const std::vector<Relation>& relations() {
  static const std::vector<Relation> r = {
      {"tableII.HFOP.SAME-ONE", "HFOP/SAME", "HFOP/ONE", '~', 0.05},
      {"tableII.HFOP.SAME-OPPO", "HFOP/SAME", "HFOP/OPPO", '>', 0.005},
      {"tableII.HFOP.ONE-OPPO", "HFOP/ONE", "HFOP/OPPO", '>', 0.005},
      {"tableII.HRP.SAME-ONE", "HRP/SAME", "HRP/ONE", '<', 0.05},
      {"tableII.HRP.SAME-OPPO", "HRP/SAME", "HRP/OPPO", '~', 0.05},
      {"tableII.HRP.ONE-OPPO", "HRP/ONE", "HRP/OPPO", '>', 0.005},
      {"tableII.ALONE.SAME-ONE", "ALONE/SAME", "ALONE/ONE", '~', 0.05},
      {"tableII.ALONE.SAME-OPPO", "ALONE/SAME", "ALONE/OPPO", '~', 0.05},
      {"tableII.ALONE.ONE-OPPO", "ALONE/ONE", "ALONE/OPPO", '~', 0.05},
      {"tableIII.SAME.ALONE-HFOP", "ALONE/SAME", "HFOP/SAME", '>', 0.005},
      {"tableIII.SAME.HRP-HFOP", "HRP/SAME", "HFOP/SAME", '>', 0.005},
      {"tableIII.ONE.ALONE-HFOP", "ALONE/ONE", "HFOP/ONE", '>', 0.005},
      {"tableIII.ONE.HRP-HFOP", "HRP/ONE", "HFOP/ONE", '>', 0.005},
      {"tableIII.OPPO.ALONE-HFOP", "ALONE/OPPO", "HFOP/OPPO", '>', 0.005},
      {"tableIII.OPPO.HRP-HFOP", "HRP/OPPO", "HFOP/OPPO", '>', 0.005},
      {"tableIII.SAME.ALONE-HRP", "ALONE/SAME", "HRP/SAME", '~', 0.05},
      {"tableIII.ONE.ALONE-HRP", "ALONE/ONE", "HRP/ONE", '<', 0.005},
      {"tableIII.OPPO.ALONE-HRP", "ALONE/OPPO", "HRP/OPPO", '>', 0.05},
      {"robot_alone.HFOP", "ROBOT_ALONE", "HFOP", '>', 0.001},
      {"robot_alone.ALONE", "ROBOT_ALONE", "ALONE", '<', 0.001}};
  return r;
}

// A t-test where the relation just holds: p one ulp inside its level ('~': p at 0.05
// exactly), the means ordered as the relation says.
TestResult holding_test(const Relation& r) {
  TestResult t;
  t.id = r.id, t.a = r.a, t.b = r.b;
  t.p = r.rel == '~' ? 0.05 : below(r.level);
  t.mean_b = 0.5, t.mean_a = r.rel == '<' ? 0.4 : 0.6;
  return t;
}

// A summary on which all 28 findings hold, each at its threshold.
RunSummary holding_summary() {
  RunSummary s;
  for (PredictorResult& p : s.predictors) p.accuracy = below(0.95);  // every one one ulp behind 1C
  s.first_crossing.accuracy = 0.95;
  s.first_crossing.mean_time_s = 0.9;
  s.completed_at_predictor_time_fraction = 0.10;
  s.crossing_to_completion_s.min = 0.1;
  s.crossing_to_completion_s.mean = 0.2;
  for (const Relation& r : relations()) s.t_tests.push_back(holding_test(r));
  for (size_t i = 0; i < 2; ++i) {
    TestResult& t = s.start_times[i];
    t.id = std::string("starts.") + (i == 0 ? "HFOP" : "HRP") + ".leader-follower";
    t.mean_a = 0.7, t.mean_b = 0.8, t.p = below(0.001);
  }
  s.dominance.human_lead_fraction = above(0.5);
  s.dominance.p = below(0.005);
  return s;
}

std::map<std::string, bool> judged(const RunSummary& s) {
  std::map<std::string, bool> m;
  for (const FindingCheck& f : check_findings(s)) m[f.id] = f.reproduced;
  return m;
}

TestResult& test_of(RunSummary& s, const std::string& id) {
  for (TestResult& t : s.t_tests)
    if (t.id == id) return t;
  for (TestResult& t : s.start_times)
    if (t.id == id) return t;
  throw std::logic_error("no test " + id);
}

// One step across a finding's threshold: the finding `id` must then fail, alone.
struct Flip {
  std::string id, what;
  std::function<void(RunSummary&)> edit;
};

std::vector<Flip> flips() {
  std::vector<Flip> f = {
      {"tableI.1C.best", "a predictor as accurate as 1C",
       [](RunSummary& s) { s.predictors[static_cast<size_t>(Predictor::kXT)].accuracy = 0.95; }},
      {"tableI.1C.over90", "1C at 90 % exactly",
       [](RunSummary& s) {
         s.first_crossing.accuracy = 0.9;
         for (PredictorResult& p : s.predictors) p.accuracy = 0.5;
       }},
      {"tableI.1C.time", "1C's mean time one ulp over 0.9 s", [](RunSummary& s) { s.first_crossing.mean_time_s = above(0.9); }},
      {"predictors.completed", "one ulp over 10 % complete",
       [](RunSummary& s) { s.completed_at_predictor_time_fraction = above(0.10); }},
      {"predictors.crossing_margin", "margin one ulp under 0.1 s",
       [](RunSummary& s) { s.crossing_to_completion_s.min = below(0.1); }},
      {"dominance.HRP.human", "p at 0.005", [](RunSummary& s) { s.dominance.p = 0.005; }},
      {"dominance.HRP.human", "human leads half exactly", [](RunSummary& s) { s.dominance.human_lead_fraction = 0.5; }},
  };
  for (const char* c : {"HFOP", "HRP"}) {
    const std::string id = std::string("starts.") + c + ".leader-follower";
    f.push_back({id, "p at 0.001", [id](RunSummary& s) { test_of(s, id).p = 0.001; }});
    f.push_back({id, "leader as late as follower", [id](RunSummary& s) { test_of(s, id).mean_a = 0.8; }});
  }
  for (const Relation& r : relations()) {
    if (r.rel == '~') {
      f.push_back({r.id, "p one ulp under 0.05", [r](RunSummary& s) { test_of(s, r.id).p = below(0.05); }});
    } else {
      f.push_back({r.id, "p at the level", [r](RunSummary& s) { test_of(s, r.id).p = r.level; }});
      f.push_back({r.id, "the means the other way round", [r](RunSummary& s) {
                     TestResult& t = test_of(s, r.id);
                     std::swap(t.mean_a, t.mean_b);
                   }});
    }
  }
  return f;
}

TEST(Findings, All28HoldOnASummaryAtEveryThreshold) {
  const std::map<std::string, bool> m = judged(holding_summary());
  EXPECT_EQ(m.size(), 28u);
  for (const auto& [id, ok] : m) EXPECT_TRUE(ok) << id;
  for (const Relation& r : relations()) EXPECT_TRUE(m.count(r.id)) << r.id;
  // The simulated column names the relation found: '~' at p = 0.05 exactly.
  for (const FindingCheck& f : check_findings(holding_summary()))
    for (const Relation& r : relations())
      if (f.id == r.id) {
        EXPECT_EQ(f.simulated.substr(0, 1), std::string(1, r.rel)) << f.id << ": " << f.simulated;
      }
}

TEST(Findings, EachFailsAloneOneStepAcrossItsThreshold) {
  std::map<std::string, int> flipped;
  for (const Flip& f : flips()) {
    RunSummary s = holding_summary();
    f.edit(s);
    const std::map<std::string, bool> m = judged(s);
    ASSERT_TRUE(m.count(f.id)) << f.id;
    EXPECT_FALSE(m.at(f.id)) << f.id << ": " << f.what;
    for (const auto& [id, ok] : m)
      if (id != f.id) {
        EXPECT_TRUE(ok) << id << " changed when " << f.id << ": " << f.what;
      }
    ++flipped[f.id];
  }
  EXPECT_EQ(flipped.size(), 28u);  // every finding has its failing case
}

// A relation's cells are those of the test of the same id (the paper's table names them
// for the report; summary.cpp builds the tests).
TEST(Findings, RelationsNameTheCellsOfTheirTest) {
  for (const paper::Finding& p : paper::kFindings) {
    if (p.check != paper::Check::kRelation) continue;
    const auto r = std::find_if(relations().begin(), relations().end(), [&](const Relation& x) { return x.id == p.id; });
    ASSERT_NE(r, relations().end()) << p.id;
    EXPECT_EQ(p.a, r->a) << p.id;
    EXPECT_EQ(p.b, r->b) << p.id;
    EXPECT_EQ(p.rel, r->rel) << p.id;
    EXPECT_EQ(p.level, r->level) << p.id;
  }
}

// Finding ids are unique, and each test-reading finding names a test analyse() makes.
TEST(Findings, IdsAreUniqueAndNameTests) {
  std::set<std::string_view> ids;
  for (const paper::Finding& p : paper::kFindings) {
    EXPECT_TRUE(ids.insert(p.id).second) << "duplicate finding id " << p.id;
    if (p.check == paper::Check::kRelation || p.check == paper::Check::kStarts) {
      EXPECT_NE(std::find(test_ids().begin(), test_ids().end(), p.id), test_ids().end()) << p.id;
    }
  }
}

// docs/analysis.md lists every finding by id: the docs follow the paper's table.
TEST(Findings, DocsListEveryFindingId) {
  std::ifstream in(std::string(DYADSIM_SOURCE_DIR) + "/docs/analysis.md");
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty());
  for (const paper::Finding& p : paper::kFindings)
    EXPECT_THAT(text.str(), testing::HasSubstr("`" + std::string(p.id) + "`")) << "docs/analysis.md lacks " << p.id;
}

}  // namespace
}  // namespace dyadsim::analysis

namespace dyadsim::analysis {
namespace {

// index.html renders report.md: as many tables, each finding, each figure with its caption
// and its data links, and the run's table; text is escaped.
TEST(ReportHtml, HasEveryTableOfTheReportEachFigureAndTheRun) {
  const RunSummary s = holding_summary();
  const auto findings = check_findings(s);
  const RunLines run = {{"command line", "dyadsim reproduce --set a=<b> --out x|y"}};
  std::ostringstream md, html;
  write_report_md(s, findings, md, run);
  write_report_html(s, findings, {{"plots/performance.png", "Performance & n"}}, html, run);
  size_t md_tables = 0;
  std::istringstream lines(md.str());
  bool in_table = false;
  for (std::string line; std::getline(lines, line);) {
    md_tables += line.starts_with("|") && !in_table;
    in_table = line.starts_with("|");
  }
  const std::string page = html.str();
  size_t html_tables = 0;
  for (size_t at = page.find("<table>"); at != std::string::npos; at = page.find("<table>", at + 1)) ++html_tables;
  EXPECT_EQ(md_tables, 5u);  // Table I, performance, findings, effect sizes, run
  EXPECT_EQ(html_tables, md_tables);
  for (const char* h : {"Table I", "Performance", "Findings", "Dominance (HRP)", "Effect sizes", "Run"})
    EXPECT_THAT(page, testing::HasSubstr("<h2>" + std::string(h))) << h;
  for (const FindingCheck& f : findings) EXPECT_THAT(page, testing::HasSubstr("<td>" + f.statement + "</td>"));
  EXPECT_THAT(page, testing::HasSubstr("<img src=\"plots/performance.png\""));
  EXPECT_THAT(page, testing::HasSubstr("Figure 1. Performance &amp; n"));
  EXPECT_THAT(page, testing::HasSubstr("<a href=\"plots/performance.dat\">data</a>"));
  EXPECT_THAT(page, testing::HasSubstr("<a href=\"choices.csv\">"));
  EXPECT_THAT(page, testing::HasSubstr("<code>dyadsim reproduce --set a=&lt;b&gt; --out x|y</code>"));
  EXPECT_LT(page.find("Figure 1."), page.find("<h2>Run"));
}

}  // namespace
}  // namespace dyadsim::analysis
