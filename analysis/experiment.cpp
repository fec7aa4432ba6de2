#include "analysis/experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "analysis/extract.h"
#include "analysis/stats.h"
#include "scenarios/agent_factory.h"
#include "scenarios/experiment.h"
#include "scenarios/protocol.h"

namespace dyadsim::analysis {

std::string describe_diverged(const std::vector<DivergedTrial>& diverged) {
  std::string s = std::to_string(diverged.size()) + " trial(s) diverged and were not scored: ";
  for (size_t i = 0; i < diverged.size() && i < 5; ++i) {
    char t[32];
    std::snprintf(t, sizeof t, "%g", diverged[i].time);
    s += (i ? "; " : "") + diverged[i].trial + " at " + t + " s (" + diverged[i].what + ")";
  }
  if (diverged.size() > 5) s += "; ...";
  return s;
}

Experiment run_experiment(const scenarios::Scenario& sc, const scenarios::AgentFactory& agents, int jobs,
                          int replication, const std::vector<controllers::Condition>& only) {
  struct Scored {
    std::vector<ChoiceRecord> records;
    std::optional<DivergedTrial> diverged;
  };
  auto trials = scenarios::expand_protocol(sc.protocol, sc.seed, replication);
  // Work that cannot change a result is not done. A training trial changes nothing unless
  // it is analysed: every trial draws its own streams, and the subjects do not learn.
  std::erase_if(trials, [&](const scenarios::TrialSpec& t) {
    return (t.training && !sc.analysis.include_training) ||
           (!only.empty() && std::find(only.begin(), only.end(), t.condition) == only.end());
  });
  const auto scored = scenarios::run_trials<Scored>(
      sc, trials, agents, {.keep_samples = true}, jobs, [&sc](const scenarios::TrialLog& log) {
        Scored s;
        if (log.ok()) s.records = extract_choices(log, sc);
        else s.diverged = DivergedTrial{log.spec.name(), log.diagnostics.time, log.diagnostics.what};
        return s;
      });
  Experiment e;
  e.trials = static_cast<int>(trials.size());
  for (const Scored& s : scored) {
    e.records.insert(e.records.end(), s.records.begin(), s.records.end());
    if (s.diverged) e.diverged.push_back(*s.diverged);
  }
  return e;
}

}  // namespace dyadsim::analysis

namespace dyadsim::analysis {

namespace {

// The fraction u of a minimum-jerk reach's duration at which it has covered `frac` of its
// distance: s(u) = 10u³ − 15u⁴ + 6u⁵ = frac, by bisection (s is increasing on [0, 1]).
double min_jerk_time_fraction(double frac) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double u = 0.5 * (lo + hi);
    (u * u * u * (10 - 15 * u + 6 * u * u) < frac ? lo : hi) = u;
  }
  return 0.5 * (lo + hi);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

RobotFit fit_robot(const std::vector<ChoiceRecord>& records, const scenarios::Scenario& sc) {
  const double u_start = min_jerk_time_fraction(sc.analysis.initiative_fraction);
  const double u_done = min_jerk_time_fraction(sc.analysis.completion_fraction);
  const double x_done = sc.analysis.completion_fraction * sc.task.x_max;
  std::vector<double> leaders, reaches;
  for (const ChoiceRecord& r : records) {
    if (r.condition != controllers::Condition::kHfop || (r.training && !sc.analysis.include_training) || r.leader < 0)
      continue;
    const int l = r.leader;
    if (r.told[l] == 0 || r.told[l] != r.chosen || !std::isfinite(r.start_time[l])) continue;
    leaders.push_back(r.start_time[l]);
    // The leader's own handle reaching the completion threshold, after its start.
    const std::vector<double>& x = r.window.position[l];
    for (size_t k = 0; k < x.size(); ++k)
      if (r.window.time(k) > r.start_time[l] && x[k] * r.chosen >= x_done) {
        reaches.push_back((r.window.time(k) - r.start_time[l]) / (u_done - u_start));
        break;
      }
  }
  RobotFit f;
  f.n = static_cast<int>(leaders.size());
  f.reaches = static_cast<int>(reaches.size());
  if (f.n < 2 || f.reaches < 1)
    throw std::invalid_argument("robot fit: " + std::to_string(f.n) + " informed HFOP leader(s) with a start time and " +
                                std::to_string(f.reaches) +
                                " with a completed reach, 2 and 1 needed: more dyads or choices, or --no-robot-fit");
  const Summary s = summarize(leaders);
  f.leader_mean_s = s.mean;
  f.leader_sd_s = s.sd;
  f.movement_time_s = median(reaches);
  f.onset_offset_s = u_start * f.movement_time_s;
  f.start_time_mean_s = std::max(0.0, f.leader_mean_s - f.onset_offset_s);
  f.start_time_sd_s = f.leader_sd_s;
  f.choice_stiffness_N_m = sc.humans["stiffness"].mean;
  return f;
}

HumanPhase human_phase(const scenarios::Scenario& sc, bool scripted, int jobs, bool fit_robot, int replication) {
  using controllers::Condition;
  const auto kind = scripted ? scenarios::AgentKind::kScripted : scenarios::AgentKind::kModel;
  HumanPhase h;
  h.fit_robot = fit_robot;
  h.scripted = scripted;
  h.replication = replication;
  h.experiment = run_experiment(sc, scenarios::make_agents(sc, kind), jobs, replication, {Condition::kHfop, Condition::kAlone});
  return h;
}

}  // namespace dyadsim::analysis

namespace dyadsim::analysis {

Reproduction complete(const HumanPhase& phase, const scenarios::Scenario& sc, int jobs) {
  using controllers::Condition;
  Reproduction r;
  r.scenario = sc;
  if (phase.fit_robot) {
    try {
      r.fit = fit_robot(phase.experiment.records, sc);
    } catch (const std::invalid_argument& e) {
      if (phase.experiment.diverged.empty()) throw;
      throw DivergedError(describe_diverged(phase.experiment.diverged) + "; so the robot could not be fitted (" +
                              e.what() + ")",
                          phase.experiment.diverged);
    }
    r.scenario.robot.movement_time_s = r.fit.movement_time_s;
    r.scenario.robot.choice_stiffness_N_m = r.fit.choice_stiffness_N_m;
    r.scenario.robot.start_time_mean_s = r.fit.start_time_mean_s;
    r.scenario.robot.start_time_sd_s = r.fit.start_time_sd_s;
    r.scenario.validate();
  }
  const auto kind = phase.scripted ? scenarios::AgentKind::kScripted : scenarios::AgentKind::kModel;
  const Experiment robot = run_experiment(r.scenario, scenarios::make_agents(r.scenario, kind), jobs, phase.replication,
                                          {Condition::kHrp, Condition::kRobotAlone});
  r.experiment = phase.experiment;
  r.experiment.records.insert(r.experiment.records.end(), robot.records.begin(), robot.records.end());
  r.experiment.diverged.insert(r.experiment.diverged.end(), robot.diverged.begin(), robot.diverged.end());
  r.experiment.trials += robot.trials;

  r.analysis = analyse(r.experiment.records, r.scenario);
  nlohmann::ordered_json& s = r.analysis.summary;
  nlohmann::ordered_json diverged = nlohmann::ordered_json::array();
  for (const auto& d : r.experiment.diverged) diverged.push_back({{"trial", d.trial}, {"time_s", d.time}, {"what", d.what}});
  s["diverged_trials"] = diverged;
  s["agents"] = phase.scripted ? "scripted" : "model";
  s["replication"] = phase.replication;
  const RobotFit& fit = r.fit;
  s["robot_fit"] = phase.fit_robot ? nlohmann::ordered_json{{"from_hfop_leaders", fit.n},
                                                            {"leader_start_mean_s", fit.leader_mean_s},
                                                            {"leader_start_sd_s", fit.leader_sd_s},
                                                            {"reaches", fit.reaches},
                                                            {"movement_time_s", fit.movement_time_s},
                                                            {"onset_offset_s", fit.onset_offset_s},
                                                            {"start_time_mean_s", fit.start_time_mean_s},
                                                            {"start_time_sd_s", fit.start_time_sd_s},
                                                            {"choice_stiffness_N_m", fit.choice_stiffness_N_m}}
                                   : nlohmann::ordered_json(nullptr);
  r.findings = check_findings(s);
  return r;
}

Reproduction reproduce(const scenarios::Scenario& sc, bool scripted, int jobs, bool fit_robot, int replication) {
  return complete(human_phase(sc, scripted, jobs, fit_robot, replication), sc, jobs);
}

}  // namespace dyadsim::analysis
