#include "analysis/report.h"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "analysis/paper.h"

namespace dyadsim::analysis {

namespace {

using controllers::Condition;

std::string fmt(double v, const char* f = "%.3f") {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string pct(double v) {
  if (!std::isfinite(v)) return "n/a";
  return fmt(100.0 * v, "%.1f") + " %";
}

FindingCheck start(const paper::Finding& f) {
  return {std::string(f.id), std::string(f.section), std::string(f.statement), std::string(f.paper), "", false};
}

// Cohen's d in words (|d| < 0.2 is conventionally negligible, however small p is).
std::string effect(const TestResult& t, const char* name = "d") {
  if (!std::isfinite(t.cohens_d)) return "";
  return std::string(", ") + name + " = " + fmt(t.cohens_d, "%.2f") + (std::abs(t.cohens_d) < 0.2 ? " (negligible)" : "");
}

// A relation of the paper's tables: a > b, a < b at the given level, or a ~ b. It counts
// with the paper's direction at the paper's level; the effect size is said beside it.
FindingCheck relation(const RunSummary& s, const paper::Finding& p) {
  FindingCheck f = start(p);
  const std::string a(p.a), b(p.b);
  f.statement = a + (p.rel == '>' ? " better than " : p.rel == '<' ? " worse than " : " no different from ") + b;
  const TestResult* t = s.test(p.id);
  if (!t || !std::isfinite(t->p)) {
    f.simulated = "n/a";
    return f;
  }
  const double d = t->mean_a - t->mean_b;
  const char sim_rel = t->p >= 0.05 ? '~' : (d > 0 ? '>' : '<');
  f.simulated = std::string(1, sim_rel) + t->marks + " (p = " + fmt(t->p, "%.2g") + effect(*t) + ")";
  f.reproduced = p.rel == '~' ? t->p >= 0.05 : (sim_rel == p.rel && t->p < p.level);
  return f;
}

FindingCheck check(const RunSummary& s, const paper::Finding& p) {
  using paper::Check;
  FindingCheck f = start(p);
  const FirstCrossingResult& c = s.first_crossing;
  switch (p.check) {
    case Check::kBest: {
      bool best = std::isfinite(c.accuracy);
      for (const PredictorResult& r : s.predictors) best = best && !(r.accuracy >= c.accuracy);
      f.simulated = pct(c.accuracy);
      f.reproduced = best;
      break;
    }
    case Check::kOver90:
      f.simulated = pct(c.accuracy);
      f.reproduced = c.accuracy > paper::kFirstCrossingOver;
      break;
    case Check::kTime:
      f.simulated = fmt(c.mean_time_s) + " s";
      f.reproduced = c.mean_time_s <= paper::kPredictorTime_s;
      break;
    case Check::kCompleted:
      f.simulated = pct(s.completed_at_predictor_time_fraction);
      f.reproduced = s.completed_at_predictor_time_fraction <= paper::kCompletedAtPredictorTimeAtMost;
      break;
    case Check::kMargin: {
      const Margin& m = s.crossing_to_completion_s;
      f.simulated = fmt(m.min) + " s min, " + fmt(m.mean) + " s mean";
      f.reproduced = m.min >= paper::kCrossingMarginMin_s;
      break;
    }
    case Check::kRelation: return relation(s, p);
    case Check::kStarts: {
      const TestResult* t = s.test(p.id);
      if (!t) throw std::logic_error("no starting-time test " + std::string(p.id));
      f.simulated = fmt(t->mean_a) + " s vs " + fmt(t->mean_b) + " s, p = " + fmt(t->p, "%.2g") + effect(*t, "d_z");
      f.reproduced = t->p < p.level && t->mean_a < t->mean_b;
      break;
    }
    case Check::kDominance: {
      const Dominance& d = s.dominance;
      f.simulated = pct(d.human_lead_fraction) + " human, p = " + fmt(d.p, "%.2g");
      f.reproduced = d.p < p.level && d.human_lead_fraction > 0.5;
      break;
    }
  }
  return f;
}

// Who led in HRP, and the conflicts: the led OPPO choices, won by the partner who led
// (analyse()'s conflicts_won_by_robot_fraction).
void write_dominance_md(const RunSummary& s, std::ostream& os) {
  const Dominance& d = s.dominance;
  const long won = std::isfinite(d.conflicts_won_by_robot_fraction)
                       ? std::lround(d.conflicts_won_by_robot_fraction * d.conflicts)
                       : 0;
  os << "\n## Dominance (HRP)\n\nThe human led " << pct(d.human_lead_fraction) << " of " << d.n
     << " led choices (paper: " << pct(paper::kHumanLeadFraction) << "; binomial p = " << fmt(d.p, "%.2g")
     << "). The robot won " << won << " of " << d.conflicts << " conflicts (HRP OPPO choices with a leader; the partner who led wins), "
     << pct(d.conflicts_won_by_robot_fraction) << ".\n";
}

// Every test's difference, its 95 % confidence interval and Cohen's d, as summary.json has them.
void write_effects_md(const RunSummary& s, std::ostream& os) {
  os << "\n## Effect sizes\n\n| test | a − b | 95 % CI | d | p | n |\n|---|---|---|---|---|---|\n";
  const auto row = [&](const TestResult& t, const char* unit) {
    os << "| `" << t.id << "` | " << fmt(t.difference, "%.4f") << unit << " | [" << fmt(t.ci95_low, "%.4f") << ", "
       << fmt(t.ci95_high, "%.4f") << "] | " << fmt(t.cohens_d, "%.2f") << " | " << fmt(t.p, "%.2g") << " | " << t.n_a
       << ", " << t.n_b << " |\n";
  };
  for (const TestResult& t : s.t_tests) row(t, "");
  for (const TestResult& t : s.start_times) row(t, " s");
  os << "\nPerformance differences are in performance units (1 − RMS / RMS_max); start-time tests are paired "
        "(leader − follower, d_z).\n";
}

}  // namespace

std::vector<FindingCheck> check_findings(const RunSummary& s) {
  std::vector<FindingCheck> out;
  for (const paper::Finding& f : paper::kFindings) out.push_back(check(s, f));
  return out;
}

void write_report_md(const RunSummary& s, const std::vector<FindingCheck>& findings, std::ostream& os,
                     const RunLines& run) {
  int reproduced = 0;
  for (const FindingCheck& f : findings) reproduced += f.reproduced;
  const ChoiceCountsByCondition& n = s.choices_recorded;
  os << "# dyadsim reproduce: the paper's results, simulated\n\n"
     << "**This run reproduces " << reproduced << " of the paper's " << findings.size() << " findings.**\n\n"
     << "Choices recorded: HFOP " << n.hfop << ", ALONE " << n.alone << ", HRP " << n.hrp << ", ROBOT_ALONE "
     << n.robot_alone << " (paper: " << paper::kChoicesHfop << ", " << paper::kChoicesAlone << ", "
     << paper::kChoicesHrp << "); analysed: " << s.choices_analysed << ".\n\n";

  os << "## Table I: predictor accuracy at " << fmt(paper::kPredictorTime_s, "%g") << " s (HFOP)\n\n"
     << "| predictor | paper | simulated | cross-validated | window (s) |\n|---|---|---|---|---|\n";
  for (const paper::PredictorAccuracy& row : paper::kTableI) {
    const PredictorResult& p = s.predictor(row.predictor);
    os << "| " << to_string(row.predictor) << " | " << fmt(100.0 * row.accuracy, "%.2f") << " % | " << pct(p.accuracy) << " | " << pct(p.cv_accuracy) << " | "
       << fmt(p.t_start_s, "%.2f") << "–" << fmt(p.t_stop_s, "%.2f") << " |\n";
  }
  const FirstCrossingResult& c = s.first_crossing;
  os << "| 1C | " << fmt(100.0 * paper::kFirstCrossingAccuracy, "%.2f") << " % (mean time "
     << fmt(paper::kFirstCrossingMeanTime_s) << " s) | " << pct(c.accuracy) << " (mean time " << fmt(c.mean_time_s)
     << " s) | — | X_TH = " << fmt(c.threshold_fraction, "%.2f") << " X_MAX |\n\n";

  os << "## Performance (mean ± SD, n)\n\n| condition | SAME | ONE | OPPO |\n|---|---|---|---|\n";
  for (Condition cond : {Condition::kHfop, Condition::kHrp, Condition::kAlone, Condition::kRobotAlone}) {
    os << "| " << controllers::to_string(cond);
    const ConditionPerformance& perf = s.performance_of(cond);
    for (const SampleStats* p : {&perf.same, &perf.one, &perf.oppo})
      os << " | " << fmt(p->mean) << " ± " << fmt(p->sd) << " (" << p->n << ")";
    os << " |\n";
  }
  os << "\n## Findings\n\n| section | finding | paper | simulated | reproduced |\n|---|---|---|---|---|\n";
  for (const FindingCheck& f : findings)
    os << "| " << f.section << " | " << f.statement << " | " << f.paper << " | " << f.simulated << " | "
       << (f.reproduced ? "yes" : "**no**") << " |\n";
  os << "\nMarks: * p < 0.05, ** p < 0.005 (Student's t-test, two-sided, equal variance; Welch's p is in "
        "summary.json). A relation counts as reproduced with the paper's direction at the paper's level; "
        "d is Cohen's d (pooled SD), d_z the paired one, |d| < 0.2 negligible.\n";
  write_dominance_md(s, os);
  write_effects_md(s, os);
  if (run.empty()) return;
  os << "\n## Run\n\n| | |\n|---|---|\n";
  for (const auto& [label, value] : run) {
    std::string cell;  // a | would end the cell
    for (char ch : value) cell += ch == '|' ? "\\|" : std::string(1, ch);
    os << "| " << label << " | `" << cell << "` |\n";
  }
}

}  // namespace dyadsim::analysis
