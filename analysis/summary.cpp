#include "analysis/summary.h"

#include <cmath>
#include <map>
#include <ostream>
#include <span>

#include "analysis/extract.h"
#include "analysis/stats.h"
#include "scenarios/protocol.h"

namespace dyadsim::analysis {

namespace {

using controllers::Condition;
using scenarios::DecisionType;
using nlohmann::ordered_json;

constexpr std::array<Condition, 4> kConditions = {Condition::kHfop, Condition::kHrp, Condition::kAlone,
                                                  Condition::kRobotAlone};
constexpr std::array<DecisionType, 3> kTypes = {DecisionType::kSame, DecisionType::kOne, DecisionType::kOppo};

// JSON has no NaN: undefined figures are null.
ordered_json number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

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

ordered_json test_json(const std::string& a, const std::string& b, std::span<const double> x,
                       std::span<const double> y) {
  const TTest s = student_t_test(x, y);
  const TTest w = welch_t_test(x, y);
  const Summary sx = summarize(x), sy = summarize(y);
  return {{"a", a}, {"b", b}, {"mean_a", number(sx.mean)}, {"mean_b", number(sy.mean)},
          {"n_a", sx.n}, {"n_b", sy.n}, {"t", number(s.t)}, {"df", number(s.df)}, {"p", number(s.p)},
          {"p_welch", number(w.p)}, {"marks", significance_marks(s.p)}};
}

}  // namespace

Analysis analyse(std::vector<ChoiceRecord>& records, const scenarios::Scenario& sc) {
  Analysis a;
  ordered_json& j = a.summary;
  const auto& ap = sc.analysis;

  // Recorded choices, training included (the paper's counts): the protocol's, whether or
  // not its training trials were simulated.
  const scenarios::ChoiceCounts n =
      scenarios::recorded_choices(scenarios::expand_protocol(sc.protocol, sc.seed), sc.task.choices_per_trial);
  const ordered_json recorded = {{"HFOP", n.hfop}, {"HRP", n.hrp}, {"ALONE", n.alone}, {"ROBOT_ALONE", n.robot_alone}};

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
  ordered_json predictors = ordered_json::object();
  for (Predictor p : kAllPredictors) {
    const PredictorFit f = fit_predictor(hfop, p, ap.predictor_time, ap.grid_step);
    a.predictors.push_back(f);
    predictors[std::string(to_string(p))] = {{"accuracy", number(f.accuracy)},
                                             {"cv_accuracy", number(f.cv_accuracy)},
                                             {"t_start_s", f.t_start},
                                             {"t_stop_s", f.t_stop},
                                             {"n", f.n}};
  }
  const FirstCrossing fc = first_crossing(hfop, ap.initiative_fraction, sc.task.x_max, ap.window);
  predictors["1C"] = {{"accuracy", number(fc.accuracy)}, {"threshold_fraction", ap.initiative_fraction},
                      {"mean_time_s", number(fc.mean_time)}, {"crossed", fc.crossed}, {"n", fc.n}};
  j["predictors"] = predictors;
  for (int i = 1; i <= 12; ++i)
    a.threshold_sweep.push_back(first_crossing(hfop, 0.05 * i, sc.task.x_max, ap.window));
  ordered_json sweep = ordered_json::array();
  for (const FirstCrossing& f : a.threshold_sweep)
    sweep.push_back({{"threshold_fraction", f.threshold_fraction}, {"accuracy", number(f.accuracy)},
                     {"mean_time_s", number(f.mean_time)}});
  j["first_crossing_vs_threshold"] = sweep;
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
  j["motions_completed_at_0_9s_fraction"] = hfop.empty() ? ordered_json(nullptr)
                                                          : ordered_json(double(complete) / hfop.size());
  j["crossing_to_completion_s"] = {{"mean", number(margins ? margin_sum / margins : kNaN)},
                                   {"min", number(margin_min)}, {"n", margins}};

  // Performance by condition × decision type.
  ordered_json perf = ordered_json::object();
  for (Condition c : kConditions) {
    ordered_json by_type = ordered_json::object();
    for (const DecisionType& t : kTypes) {
      const Summary s = summarize(performance_of(analysed, c, &t));
      by_type[std::string(scenarios::to_string(t))] = {{"mean", number(s.mean)}, {"sd", number(s.sd)}, {"n", s.n}};
    }
    const Summary all = summarize(performance_of(analysed, c, nullptr));
    by_type["ALL"] = {{"mean", number(all.mean)}, {"sd", number(all.sd)}, {"n", all.n}};
    perf[std::string(controllers::to_string(c))] = by_type;
  }
  j["performance"] = perf;
  j["rms_max_m"] = number(a.rms_max);

  // Tables II and III, and the robot alone.
  ordered_json tests = ordered_json::array();
  const std::array<std::pair<DecisionType, DecisionType>, 3> type_pairs = {
      {{DecisionType::kSame, DecisionType::kOne}, {DecisionType::kSame, DecisionType::kOppo},
       {DecisionType::kOne, DecisionType::kOppo}}};
  for (Condition c : {Condition::kHfop, Condition::kHrp, Condition::kAlone})
    for (const auto& [x, y] : type_pairs)
      tests.push_back(test_json(cell(c, &x), cell(c, &y), performance_of(analysed, c, &x), performance_of(analysed, c, &y)));
  const std::array<std::pair<Condition, Condition>, 3> cond_pairs = {
      {{Condition::kAlone, Condition::kHfop}, {Condition::kHrp, Condition::kHfop}, {Condition::kAlone, Condition::kHrp}}};
  for (const DecisionType& t : kTypes)
    for (const auto& [x, y] : cond_pairs)
      tests.push_back(test_json(cell(x, &t), cell(y, &t), performance_of(analysed, x, &t), performance_of(analysed, y, &t)));
  for (Condition c : {Condition::kHfop, Condition::kAlone})
    tests.push_back(test_json(cell(Condition::kRobotAlone, nullptr), cell(c, nullptr),
                              performance_of(analysed, Condition::kRobotAlone, nullptr), performance_of(analysed, c, nullptr)));
  j["t_tests"] = tests;

  // Starting times of leaders and followers.
  ordered_json starts = ordered_json::object();
  for (Condition c : {Condition::kHfop, Condition::kHrp}) {
    std::vector<double> lead, follow;
    for (const ChoiceRecord* r : analysed)
      if (r->condition == c && r->leader >= 0) {
        lead.push_back(r->start_time[r->leader]);
        follow.push_back(r->start_time[1 - r->leader]);
      }
    // Leader and follower of the same choice are a pair: a paired Student's t-test (the
    // two-sample Welch test is reported beside it).
    const Summary l = summarize(lead), f = summarize(follow);
    const TTest t = paired_t_test(lead, follow);
    starts[std::string(controllers::to_string(c))] = {{"leader_mean_s", number(l.mean)}, {"follower_mean_s", number(f.mean)},
                                                      {"n_leader", l.n}, {"n_follower", f.n},
                                                      {"t", number(t.t)}, {"df", number(t.df)}, {"p", number(t.p)},
                                                      {"p_welch", number(welch_t_test(lead, follow).p)}};
  }
  j["start_times"] = starts;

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
  j["dominance"] = {{"human_lead_fraction", number(led ? double(human) / led : kNaN)},
                    {"robot_lead_fraction", number(led ? double(led - human) / led : kNaN)},
                    {"n", led}, {"p", number(b.p)},
                    {"conflicts_won_by_robot_fraction", number(conflicts ? double(robot_won) / conflicts : kNaN)},
                    {"conflicts", conflicts}};
  j["choices_recorded"] = recorded;
  j["choices_analysed"] = analysed.size();
  return a;
}

scenarios::Table choices_table(const std::vector<ChoiceRecord>& records, const Analysis& a) {
  const std::vector<ChoiceRecord>& c = records;
  scenarios::Table t;
  t.rows = c.size();
  auto integer = [&](const char* name, auto get) {
    t.add_integer(name, [&c, get](std::size_t r) { return static_cast<std::int64_t>(get(c[r])); });
  };
  auto real = [&](const char* name, auto get) { t.add_real(name, [&c, get](std::size_t r) { return get(c[r]); }); };
  integer("experiment", [](const ChoiceRecord& r) { return r.replication; });
  integer("dyad", [](const ChoiceRecord& r) { return r.dyad; });
  t.add_text("trial", [&c](std::size_t r) -> std::string_view { return c[r].trial; });
  integer("session_index", [](const ChoiceRecord& r) { return r.session_index; });
  t.add_text("condition", [&c](std::size_t r) { return controllers::to_string(c[r].condition); });
  integer("training", [](const ChoiceRecord& r) { return r.training ? 1 : 0; });
  integer("unit", [](const ChoiceRecord& r) { return r.unit; });
  integer("choice", [](const ChoiceRecord& r) { return r.choice; });
  t.add_text("decision_type", [&c](std::size_t r) { return scenarios::to_string(c[r].decision_type); });
  integer("told_0", [](const ChoiceRecord& r) { return r.told[0]; });
  integer("told_1", [](const ChoiceRecord& r) { return r.told[1]; });
  t.add_text("role_1", [&c](std::size_t r) -> std::string_view {
    return c[r].partners < 2 ? "none" : c[r].role[1] == controllers::Role::kRobot ? "robot" : "human";
  });
  integer("chosen", [](const ChoiceRecord& r) { return r.chosen; });
  real("rms_m", [](const ChoiceRecord& r) { return r.rms; });
  real("performance", [](const ChoiceRecord& r) { return r.performance; });
  real("start_time_0_s", [](const ChoiceRecord& r) { return r.start_time[0]; });
  real("start_time_1_s", [](const ChoiceRecord& r) { return r.start_time[1]; });
  real("first_crossing_time_s", [](const ChoiceRecord& r) { return r.first_crossing_time; });
  integer("first_crossing_side", [](const ChoiceRecord& r) { return r.first_crossing_side; });
  real("completion_time_s", [](const ChoiceRecord& r) { return r.completion_time; });
  integer("leader", [](const ChoiceRecord& r) { return r.leader; });
  for (const PredictorFit& f : a.predictors)
    t.add_real(std::string(to_string(f.predictor)),
               [&c, f](std::size_t r) { return predictor_value(c[r], f.predictor, f.t_start, f.t_stop); });
  return t;
}

void write_choices_csv(const std::vector<ChoiceRecord>& records, const Analysis& a, std::ostream& os) {
  scenarios::write_csv(choices_table(records, a), os, "NA");
}

}  // namespace dyadsim::analysis
