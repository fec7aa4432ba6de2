#include "experiment/calibrate.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "experiment/experiment.h"
#include "analysis/summary_json.h"
#include "scenarios/agent_factory.h"
#include "scenarios/renamed_keys.h"

namespace dyadsim::experiment {

using analysis::RunSummary;
using analysis::TestResult;

using controllers::Condition;

namespace {

bool has(const std::vector<Condition>& conditions, Condition c) {
  return std::find(conditions.begin(), conditions.end(), c) != conditions.end();
}
// The robot conditions: the robot is fitted from the same replication's HFOP humans.
bool with_robot(const std::vector<Condition>& conditions) {
  return has(conditions, Condition::kHrp) || has(conditions, Condition::kRobotAlone);
}

[[noreturn]] void bad(const std::filesystem::path& f, const std::string& what) {
  throw std::invalid_argument(f.string() + ": " + what);
}

void only_keys(const YAML::Node& n, const std::filesystem::path& f, const std::string& where,
               std::initializer_list<const char*> allowed) {
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) bad(f, "unknown key '" + where + k + "'");
  }
}

double number(const YAML::Node& n, const std::filesystem::path& f, const std::string& key) {
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    bad(f, key + ": expected a number");
  }
}

std::string format(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A statistic of a test by name; nullptr for an unknown name.
const double* statistic(const TestResult& t, std::string_view stat, double& storage) {
  if (stat == "n_a" || stat == "n_b") {
    storage = stat == "n_a" ? t.n_a : t.n_b;
    return &storage;
  }
  const std::array<std::pair<std::string_view, const double*>, 6> named = {
      {{"mean_a", &t.mean_a}, {"mean_b", &t.mean_b}, {"t", &t.t}, {"df", &t.df}, {"p", &t.p}, {"p_welch", &t.p_welch}}};
  for (const auto& [name, v] : named)
    if (name == stat) return v;
  return nullptr;
}

// A pointer into one of summary.json's arrays: its figures move when the array does.
bool through_an_array(const std::string& pointer) {
  for (size_t a = 1, b = 0; a <= pointer.size(); a = b + 1) {
    b = std::min(pointer.find('/', a), pointer.size());
    const std::string token = pointer.substr(a, b - a);
    if (token == "-" || (!token.empty() && token.find_first_not_of("0123456789") == std::string::npos)) return true;
  }
  return false;
}

}  // namespace

std::string CalibrationTarget::figure() const { return test.empty() ? summary : test + "/" + stat; }

// Null (a statistic undefined in this replication) reads as NaN. A figure that summary.json
// does not have is a mistake in the targets file, not a NaN.
double CalibrationTarget::read(const RunSummary& s) const {
  if (!test.empty()) {
    const TestResult* t = s.test(test);
    double storage = 0.0;
    const double* v = t ? statistic(*t, stat, storage) : nullptr;
    if (!v) throw std::invalid_argument("calibration target '" + figure() + "': no such figure in summary.json");
    return *v;
  }
  const nlohmann::ordered_json j = analysis::to_json(s);
  const nlohmann::ordered_json::json_pointer p(summary);
  if (!j.contains(p))
    throw std::invalid_argument("calibration target '" + summary + "': no such figure in summary.json");
  const auto& v = j.at(p);
  if (v.is_null()) return NAN;
  if (!v.is_number())
    throw std::invalid_argument("calibration target '" + summary + "': summary.json holds " +
                                std::string(v.type_name()) + " there, not a number");
  return v.get<double>();
}

namespace {

// A target's figure named in a targets file: a known test id and statistic, or a pointer
// to a number outside summary.json's arrays.
void check_figure(const CalibrationTarget& c, const std::filesystem::path& file) {
  if (!c.test.empty()) {
    const std::vector<std::string>& ids = analysis::test_ids();
    if (std::find(ids.begin(), ids.end(), c.test) == ids.end()) {
      std::string known;
      for (const std::string& id : ids) known += (known.empty() ? "" : ", ") + id;
      bad(file, "targets[].test = '" + c.test + "': unknown test id (known: " + known + ")");
    }
    TestResult t;
    double storage = 0.0;
    if (!statistic(t, c.stat, storage))
      bad(file, "targets[" + c.test + "].stat = '" + c.stat + "': expected mean_a, mean_b, n_a, n_b, t, df, p or p_welch");
    return;
  }
  try {
    (void)nlohmann::ordered_json::json_pointer(c.summary);
  } catch (const nlohmann::json::exception&) {
    bad(file, "targets[].summary = '" + c.summary + "': expected a JSON pointer into summary.json, e.g. /predictors/1C/accuracy");
  }
  if (through_an_array(c.summary))
    bad(file, "targets[].summary = '" + c.summary +
                  "': an array index, which moves when the array does; name a test by its id instead, e.g. "
                  "{test: tableII.HFOP.SAME-OPPO, stat: t} (scenarios/calibration/README.md)");
  if (!analysis::to_json(RunSummary{}).contains(nlohmann::ordered_json::json_pointer(c.summary)))
    bad(file, "targets[].summary = '" + c.summary + "': no such figure in summary.json");
}

}  // namespace

double CalibrationTarget::deviation(double simulated) const {
  const double d = (simulated - value) / scale;
  switch (bound) {
    case Bound::kAtLeast: return std::min(d, 0.0);
    case Bound::kAtMost: return std::max(d, 0.0);
    case Bound::kValue: break;
  }
  return d;
}

CalibrationSpec load_calibration_spec(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    bad(file, std::string("cannot read: ") + e.what());
  }
  if (!root.IsMap()) bad(file, "expected a map with targets and parameters");
  only_keys(root, file, "", {"targets", "parameters", "conditions", "evaluations", "replications"});
  CalibrationSpec s;
  for (const auto& t : root["targets"]) {
    only_keys(t, file, "targets[].", {"test", "stat", "summary", "value", "at_least", "at_most", "scale", "weight"});
    CalibrationTarget c;
    if (bool(t["test"]) == bool(t["summary"])) bad(file, "targets[]: needs exactly one of test, summary");
    if (t["stat"] && !t["test"]) bad(file, "targets[" + t["summary"].as<std::string>() + "].stat: only with test");
    if (t["test"]) c.test = t["test"].as<std::string>();
    if (t["stat"]) c.stat = t["stat"].as<std::string>();
    if (t["summary"]) c.summary = t["summary"].as<std::string>();
    check_figure(c, file);
    using Bound = CalibrationTarget::Bound;
    const std::array<std::pair<const char*, Bound>, 3> kinds = {
        {{"value", Bound::kValue}, {"at_least", Bound::kAtLeast}, {"at_most", Bound::kAtMost}}};
    int given = 0;
    for (const auto& [name, bound] : kinds)
      if (t[name]) {
        ++given;
        c.bound = bound;
        c.value = number(t[name], file, std::string("targets[].") + name);
      }
    if (given != 1) bad(file, "targets[" + c.figure() + "]: needs exactly one of value, at_least, at_most");
    if (t["scale"]) c.scale = number(t["scale"], file, "targets[].scale");
    if (t["weight"]) c.weight = number(t["weight"], file, "targets[].weight");
    if (!(c.scale > 0)) bad(file, "targets[" + c.figure() + "].scale = " + format(c.scale) + ": must be > 0");
    if (!(c.weight >= 0)) bad(file, "targets[" + c.figure() + "].weight = " + format(c.weight) + ": must be >= 0");
    s.targets.push_back(c);
  }
  const std::vector<std::string> keys = scenarios::scenario_keys();
  for (const auto& p : root["parameters"]) {
    only_keys(p, file, "parameters[].", {"key", "step"});
    CalibrationParameter c{p["key"].as<std::string>(), number(p["step"], file, "parameters[].step")};
    if (const auto to = scenarios::renamed_to(c.key)) bad(file, "parameters: " + c.key + ": " + scenarios::renamed_text(*to));
    if (std::find(keys.begin(), keys.end(), c.key) == keys.end()) bad(file, "parameters: unknown scenario key '" + c.key + "'");
    if (!(c.step > 0)) bad(file, "parameters[" + c.key + "].step = " + format(c.step) + ": must be > 0");
    s.parameters.push_back(c);
  }
  if (root["conditions"]) {
    s.conditions.clear();
    for (const auto& c : root["conditions"]) {
      const auto cond = controllers::condition_from_string(c.as<std::string>());
      if (!cond) bad(file, "conditions: unknown condition '" + c.as<std::string>() + "'");
      s.conditions.push_back(*cond);
    }
  }
  if (with_robot(s.conditions) && !(has(s.conditions, Condition::kHfop) && has(s.conditions, Condition::kAlone)))
    bad(file, "conditions: HRP and ROBOT_ALONE need HFOP and ALONE too (the robot is fitted from their humans)");
  if (root["evaluations"]) s.evaluations = root["evaluations"].as<int>();
  if (root["replications"]) s.replications = root["replications"].as<int>();
  if (s.targets.empty() || s.parameters.empty()) bad(file, "needs at least one target and one parameter");
  if (s.evaluations < 1) bad(file, "evaluations = " + std::to_string(s.evaluations) + ": must be >= 1");
  if (s.replications < 1) bad(file, "replications = " + std::to_string(s.replications) + ": must be >= 1");
  return s;
}

CalibrationResult calibrate(const scenarios::Scenario& start, const CalibrationSpec& spec, int jobs,
                            const std::function<void(const CalibrationStep&)>& progress) {
  const size_t n = spec.parameters.size();
  // The parameters' current values, by key.
  std::vector<double> x(n), step(n);
  for (size_t i = 0; i < n; ++i) {
    x[i] = scenarios::get_number(start, spec.parameters[i].key, "calibrate");
    step[i] = spec.parameters[i].step;
  }

  const bool whole_replications = with_robot(spec.conditions);

  CalibrationResult result;
  auto evaluate = [&](const std::vector<double>& v, bool& valid) {
    CalibrationStep st;
    st.evaluation = static_cast<int>(result.steps.size());
    st.values = v;
    scenarios::Scenario s = start;
    for (size_t i = 0; i < n; ++i) scenarios::set(s, spec.parameters[i].key, v[i], "calibrate");
    try {
      s.validate();
      valid = true;
    } catch (const std::invalid_argument&) {
      valid = false;  // outside a parameter's range: not a candidate
      st.loss = INFINITY;
      return std::pair{st, s};
    }
    std::vector<double> sum(spec.targets.size(), 0.0);
    bool diverged = false;
    for (int r = 0; r < spec.replications; ++r) {
      analysis::RunSummary summary;
      if (whole_replications) {
        // The robot conditions need the robot fitted from this candidate's HFOP humans, as
        // `reproduce` does: the whole replication runs.
        try {
          Reproduction rep = reproduce(s, {.jobs = jobs, .replication = r});
          diverged = diverged || !rep.experiment.diverged.empty();
          summary = std::move(rep.analysis.summary);
        } catch (const DivergedError&) {
          diverged = true;
          break;
        }
      } else {
        Experiment e = run_experiment(s, scenarios::make_agents(s), jobs, r, spec.conditions);
        diverged = diverged || !e.diverged.empty();
        summary = analysis::analyse(e.records, s).summary;
      }
      for (size_t k = 0; k < spec.targets.size(); ++k) sum[k] += spec.targets[k].read(summary);
    }
    for (size_t k = 0; k < spec.targets.size(); ++k) {
      const CalibrationTarget& t = spec.targets[k];
      const double sim = sum[k] / spec.replications;  // NaN if undefined in any replication
      st.simulated.push_back(sim);
      const double d = std::isfinite(sim) ? t.deviation(sim) : 10.0;  // undefined: a large penalty
      st.loss += t.weight * d * d;
    }
    if (diverged) st.loss = INFINITY;
    return std::pair{st, s};
  };

  bool valid = false;
  auto [first, first_s] = evaluate(x, valid);
  first.accepted = true;
  result.best = first_s;
  result.best_loss = first.loss;
  result.steps.push_back(first);
  if (progress) progress(first);

  // Coordinate descent: try each parameter up and down by its step; keep improvements;
  // after a pass without one, halve every step.
  while (static_cast<int>(result.steps.size()) < spec.evaluations) {
    bool improved = false;
    for (size_t i = 0; i < n && static_cast<int>(result.steps.size()) < spec.evaluations; ++i)
      for (double dir : {+1.0, -1.0}) {
        if (static_cast<int>(result.steps.size()) >= spec.evaluations) break;
        std::vector<double> y = x;
        y[i] += dir * step[i];
        auto [st, s] = evaluate(y, valid);
        st.accepted = valid && st.loss < result.best_loss;
        if (st.accepted) {
          x = y;
          result.best = s;
          result.best_loss = st.loss;
          improved = true;
        }
        result.steps.push_back(st);
        if (progress) progress(result.steps.back());
        if (st.accepted) break;  // keep going in this direction next pass
      }
    if (!improved)
      for (double& s : step) s *= 0.5;
  }
  return result;
}

}  // namespace dyadsim::experiment
