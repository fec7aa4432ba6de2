#include "analysis/summary.h"

#include <cmath>
#include <map>
#include <optional>
#include <ostream>
#include <span>

#include "analysis/extract.h"
#include "analysis/stats.h"
#include "scenarios/protocol.h"

namespace dyadsim::analysis {

namespace {

using controllers::Condition;
using scenarios::DecisionType;

constexpr std::array<Condition, 4> kConditions = {Condition::kHfop, Condition::kHrp, Condition::kAlone,
                                                  Condition::kRobotAlone};
constexpr std::array<DecisionType, 3> kTypes = {DecisionType::kSame, DecisionType::kOne, DecisionType::kOppo};

std::vector<double> performance_of(const std::vector<const ChoiceRecord*>& s, Condition c,
                                   const DecisionType* type) {
  std::vector<double> v;
  for (const ChoiceRecord* r : s)
    if (r->condition == c && (!type || r->decision_type == *type)) v.push_back(r->performance);
  return v;
}

// "HFOP/SAME", or "HFOP" for all decision types.
std::string cell(Condition c, const DecisionType* t) {
  std::string s(controllers::to_string(c));
  if (t) s.append("/").append(scenarios::to_string(*t));
  return s;
}

// One two-sample comparison of summary.json's t_tests: its id and the cells compared.
struct PlannedTest {
  std::string id;
  Condition ca, cb;
  std::optional<DecisionType> ta, tb;  // none: all decision types
};

// Table II (types within a condition), Table III (conditions within a type), the robot alone.
std::vector<PlannedTest> test_plan() {
  std::vector<PlannedTest> plan;
  const std::array<std::pair<DecisionType, DecisionType>, 3> type_pairs = {
      {{DecisionType::kSame, DecisionType::kOne}, {DecisionType::kSame, DecisionType::kOppo},
       {DecisionType::kOne, DecisionType::kOppo}}};
  for (Condition c : {Condition::kHfop, Condition::kHrp, Condition::kAlone})
    for (const auto& [x, y] : type_pairs)
      plan.push_back({"tableII." + std::string(controllers::to_string(c)) + "." + std::string(scenarios::to_string(x)) +
                          "-" + std::string(scenarios::to_string(y)),
                      c, c, x, y});
  const std::array<std::pair<Condition, Condition>, 3> cond_pairs = {
      {{Condition::kAlone, Condition::kHfop}, {Condition::kHrp, Condition::kHfop}, {Condition::kAlone, Condition::kHrp}}};
  for (const DecisionType& t : kTypes)
    for (const auto& [x, y] : cond_pairs)
      plan.push_back({"tableIII." + std::string(scenarios::to_string(t)) + "." + std::string(controllers::to_string(x)) +
                          "-" + std::string(controllers::to_string(y)),
                      x, y, t, t});
  for (Condition c : {Condition::kHfop, Condition::kAlone})
    plan.push_back({"robot_alone." + std::string(controllers::to_string(c)), Condition::kRobotAlone, c, {}, {}});
  return plan;
}

constexpr std::array<Condition, 2> kStartConditions = {Condition::kHfop, Condition::kHrp};
std::string start_id(Condition c) { return "starts." + std::string(controllers::to_string(c)) + ".leader-follower"; }

TestResult two_sample(std::string id, const std::string& a, const std::string& b, std::span<const double> x,
                      std::span<const double> y) {
  const TTest s = student_t_test(x, y);
  const TTest w = welch_t_test(x, y);
  const SampleStats sx = summarize(x), sy = summarize(y);
  return {std::move(id), a,        b,         sx.mean, sy.mean, sx.n, sy.n, s.t, s.df, s.p, w.p, significance_marks(s.p),
          s.difference,  s.ci_low, s.ci_high, s.cohens_d};
}

}  // namespace

const SampleStats& ConditionPerformance::of(DecisionType t) const {
  switch (t) {
    case DecisionType::kOne: return one;
    case DecisionType::kOppo: return oppo;
    case DecisionType::kSame: break;
  }
  return same;
}

const ConditionPerformance& RunSummary::performance_of(Condition c) const {
  return performance.at(static_cast<size_t>(c));
}

const PredictorResult& RunSummary::predictor(Predictor p) const { return predictors.at(static_cast<size_t>(p)); }

const TestResult* RunSummary::test(std::string_view id) const {
  for (const TestResult& t : t_tests)
    if (t.id == id) return &t;
  for (const TestResult& t : start_times)
    if (t.id == id) return &t;
  return nullptr;
}

const std::vector<std::string>& test_ids() {
  static const std::vector<std::string> ids = [] {
    std::vector<std::string> v;
    for (const PlannedTest& t : test_plan()) v.push_back(t.id);
    for (Condition c : kStartConditions) v.push_back(start_id(c));
    return v;
  }();
  return ids;
}

Analysis analyse(std::vector<ChoiceRecord>& records, const scenarios::Scenario& sc) {
  Analysis a;
  RunSummary& j = a.summary;
  const auto& ap = sc.analysis;

  // Recorded choices, training included (the paper's counts): the protocol's, whether or
  // not its training trials were simulated.
  const scenarios::ChoiceCounts n =
      scenarios::recorded_choices(scenarios::expand_protocol(sc.protocol, sc.seed), sc.task.choices_per_trial);
  j.choices_recorded = {n.hfop, n.hrp, n.alone, n.robot_alone};

  // The analysed sample, and its performance.
  std::vector<ChoiceRecord*> analysed_mut;
  for (ChoiceRecord& r : records)
    if (ap.include_training || !r.training) analysed_mut.push_back(&r);
  a.rms_max = assign_performance(analysed_mut);
  const std::vector<const ChoiceRecord*> analysed(analysed_mut.begin(), analysed_mut.end());
  std::vector<const ChoiceRecord*> hfop;
  for (const ChoiceRecord* r : analysed)
    if (r->condition == Condition::kHfop) hfop.push_back(r);

  // Table I: predictors on the human-human (HFOP) choices.
  for (Predictor p : kAllPredictors) {
    const PredictorFit f = fit_predictor(hfop, p, ap.predictor_time, ap.grid_step);
    a.predictors.push_back(f);
    j.predictors.at(static_cast<size_t>(p)) = {f.accuracy, f.cv_accuracy, f.t_start, f.t_stop, f.n};
  }
  const FirstCrossing fc = first_crossing(hfop, ap.initiative_fraction, sc.task.x_max, ap.window);
  j.first_crossing = {fc.accuracy, ap.initiative_fraction, fc.mean_time, fc.crossed, fc.n};
  for (int i = 1; i <= 12; ++i)
    a.threshold_sweep.push_back(first_crossing(hfop, 0.05 * i, sc.task.x_max, ap.window));
  for (const FirstCrossing& f : a.threshold_sweep)
    j.first_crossing_vs_threshold.push_back({f.threshold_fraction, f.accuracy, f.mean_time});
  a.accuracy_curve = accuracy_vs_time(hfop, ap.initiative_fraction, sc.task.x_max, ap.window, ap.grid_step);

  // Motion completion and its margin after the first crossing.
  int complete = 0, margins = 0;
  double margin_sum = 0.0, margin_min = kNaN;
  for (const ChoiceRecord* r : hfop) {
    complete += r->completion_time <= ap.predictor_time;
    const double m = r->completion_time - r->first_crossing_time;
    if (std::isfinite(m)) {
      ++margins;
      margin_sum += m;
      if (!(m >= margin_min)) margin_min = m;
    }
  }
  j.completed_at_predictor_time_fraction = hfop.empty() ? kNaN : double(complete) / hfop.size();
  j.crossing_to_completion_s = {margins ? margin_sum / margins : kNaN, margin_min, margins};

  // Performance by condition × decision type.
  for (Condition c : kConditions) {
    ConditionPerformance& p = j.performance.at(static_cast<size_t>(c));
    SampleStats* by_type[] = {&p.same, &p.one, &p.oppo};  // kTypes order
    for (size_t k = 0; k < kTypes.size(); ++k) *by_type[k] = summarize(performance_of(analysed, c, &kTypes[k]));
    p.all = summarize(performance_of(analysed, c, nullptr));
  }
  j.rms_max_m = a.rms_max;

  // Tables II and III, and the robot alone.
  for (const PlannedTest& t : test_plan()) {
    const DecisionType* ta = t.ta ? &*t.ta : nullptr;
    const DecisionType* tb = t.tb ? &*t.tb : nullptr;
    j.t_tests.push_back(two_sample(t.id, cell(t.ca, ta), cell(t.cb, tb), performance_of(analysed, t.ca, ta),
                                   performance_of(analysed, t.cb, tb)));
  }

  // Starting times of leaders and followers.
  for (size_t i = 0; i < kStartConditions.size(); ++i) {
    const Condition c = kStartConditions[i];
    std::vector<double> lead, follow;
    for (const ChoiceRecord* r : analysed)
      if (r->condition == c && r->leader >= 0) {
        lead.push_back(r->start_time[r->leader]);
        follow.push_back(r->start_time[1 - r->leader]);
      }
    // Leader and follower of the same choice are a pair: a paired Student's t-test (the
    // two-sample Welch test is reported beside it).
    const SampleStats l = summarize(lead), f = summarize(follow);
    const TTest t = paired_t_test(lead, follow);
    j.start_times[i] = {start_id(c), "leaders", "followers", l.mean, f.mean, l.n, f.n,
                        t.t, t.df, t.p, welch_t_test(lead, follow).p, "", t.difference, t.ci_low, t.ci_high, t.cohens_d};
  }

  // Dominance in HRP: who led, the human (partner 0) or the robot.
  // Conflicts (OPPO) won by the robot: its side was taken.
  int human = 0, led = 0, conflicts = 0, robot_won = 0;
  for (const ChoiceRecord* r : analysed)
    if (r->condition == Condition::kHrp && r->leader >= 0) {
      ++led;
      human += r->leader == 0;
      if (r->decision_type == DecisionType::kOppo) {
        ++conflicts;
        robot_won += r->leader == 1;
      }
    }
  const BinomialTest b = binomial_test(human, led, 0.5);
  j.dominance = {led ? double(human) / led : kNaN, led ? double(led - human) / led : kNaN, led, b.p,
                 conflicts ? double(robot_won) / conflicts : kNaN, conflicts};
  j.choices_analysed = static_cast<int>(analysed.size());
  return a;
}

scenarios::Table choices_table(const std::vector<ChoiceRecord>& records, const Analysis& a) {
  const std::vector<ChoiceRecord>& c = records;
  scenarios::Table t;
  t.rows = c.size();
  // `missing`: the code that means "no value", written as NA (docs/data.md).
  auto integer = [&](const char* name, auto get, std::optional<std::int64_t> missing = std::nullopt) {
    t.add_integer(name, [&c, get](std::size_t r) { return static_cast<std::int64_t>(get(c[r])); }, missing);
  };
  auto real = [&](const char* name, auto get) { t.add_real(name, [&c, get](std::size_t r) { return get(c[r]); }); };
  integer("replication", [](const ChoiceRecord& r) { return r.replication; });
  integer("dyad", [](const ChoiceRecord& r) { return r.dyad; });
  t.add_text("trial", [&c](std::size_t r) -> std::string_view { return c[r].trial; });
  integer("session_index", [](const ChoiceRecord& r) { return r.session_index; });
  t.add_text("condition", [&c](std::size_t r) { return controllers::to_string(c[r].condition); });
  integer("training", [](const ChoiceRecord& r) { return r.training ? 1 : 0; });
  integer("unit", [](const ChoiceRecord& r) { return r.unit; });
  integer("choice", [](const ChoiceRecord& r) { return r.choice; });
  t.add_text("decision_type", [&c](std::size_t r) { return scenarios::to_string(c[r].decision_type); });
  // A side as its code (docs/data.md): -1 left, +1 right, 0 none.
  integer("told_0", [](const ChoiceRecord& r) { return sign(r.told[0]); });
  integer("told_1", [](const ChoiceRecord& r) { return sign(r.told[1]); });
  t.add_text("role_1", [&c](std::size_t r) -> std::string_view {  // empty (NA): the unit has one partner
    return c[r].partners < 2 ? "" : c[r].role[1] == controllers::Role::kRobot ? "robot" : "human";
  });
  integer("chosen", [](const ChoiceRecord& r) { return sign(r.chosen); });
  real("rms_m", [](const ChoiceRecord& r) { return r.rms; });
  real("performance", [](const ChoiceRecord& r) { return r.performance; });
  real("start_time_0_s", [](const ChoiceRecord& r) { return r.start_time[0]; });
  real("start_time_1_s", [](const ChoiceRecord& r) { return r.start_time[1]; });
  real("first_crossing_time_s", [](const ChoiceRecord& r) { return r.first_crossing_time; });
  integer("first_crossing_side", [](const ChoiceRecord& r) { return sign(r.first_crossing_side); }, 0);  // 0: no crossing
  real("completion_time_s", [](const ChoiceRecord& r) { return r.completion_time; });
  integer("leader", [](const ChoiceRecord& r) { return r.leader; }, -1);
  for (const PredictorFit& f : a.predictors)
    t.add_real(std::string(to_string(f.predictor)) + "_" + std::string(unit_suffix(f.predictor)),
               [&c, f](std::size_t r) { return predictor_value(c[r], f.predictor, f.t_start, f.t_stop); });
  return t;
}

void write_choices_csv(const std::vector<ChoiceRecord>& records, const Analysis& a, std::ostream& os) {
  scenarios::write_csv(choices_table(records, a), os, "NA");
}

}  // namespace dyadsim::analysis
