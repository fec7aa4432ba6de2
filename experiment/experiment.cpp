#include "experiment/experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "analysis/extract.h"
#include "analysis/stats.h"
#include "experiment/robot_probe.h"
#include "scenarios/agent_factory.h"
#include "scenarios/run_trials.h"
#include "scenarios/protocol.h"

namespace dyadsim::experiment {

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

std::vector<scenarios::TrialSpec> experiment_trials(const scenarios::Scenario& sc, int replication,
                                                    const std::vector<controllers::Condition>& only) {
  auto trials = scenarios::expand_protocol(sc.protocol, sc.seed, replication);
  // Work that cannot change a result is not done. A training trial changes nothing unless
  // it is analysed: every trial draws its own streams, and the subjects do not learn.
  std::erase_if(trials, [&](const scenarios::TrialSpec& t) {
    return (t.training && !sc.analysis.include_training) ||
           (!only.empty() && std::find(only.begin(), only.end(), t.condition) == only.end());
  });
  return trials;
}

Experiment run_experiment(const scenarios::Scenario& sc, const scenarios::AgentFactory& agents, int jobs,
                          int replication, const std::vector<controllers::Condition>& only,
                          const TrialDone& trial_done) {
  struct Scored {
    std::vector<ChoiceRecord> records;
    std::vector<double> alone_body_rms;
    std::optional<DivergedTrial> diverged;
  };
  const auto trials = experiment_trials(sc, replication, only);
  const auto scored = scenarios::run_trials<Scored>(
      sc, trials, agents, {.keep_samples = true}, jobs, [&sc, &trial_done](const scenarios::TrialLog& log) {
        Scored s;
        if (log.ok()) {
          s.records = analysis::extract_choices(log, sc);
          if (log.spec.condition == controllers::Condition::kAlone) s.alone_body_rms = analysis::body_tracking_rms(log);
        }
        else s.diverged = DivergedTrial{log.spec.name(), log.diagnostics.time, log.diagnostics.what};
        if (trial_done) trial_done(log.spec.name());
        return s;
      });
  Experiment e;
  e.trials = static_cast<int>(trials.size());
  for (const Scored& s : scored) {
    e.records.insert(e.records.end(), s.records.begin(), s.records.end());
    e.alone_body_rms.insert(e.alone_body_rms.end(), s.alone_body_rms.begin(), s.alone_body_rms.end());
    if (s.diverged) e.diverged.push_back(*s.diverged);
  }
  return e;
}


HumanPhase human_phase(const scenarios::Scenario& sc, const RunOptions& options) {
  using controllers::Condition;
  HumanPhase h;
  h.options = options;
  h.options.partner = {};
  h.experiment = run_experiment(sc, scenarios::make_agents(sc, options.agents), options.jobs, options.replication,
                                {Condition::kHfop, Condition::kAlone}, options.trial_done);
  return h;
}


Reproduction complete(const HumanPhase& phase, const scenarios::Scenario& sc, int jobs,
                      const scenarios::PartnerFactory& partner) {
  using controllers::Condition;
  Reproduction r;
  r.scenario = sc;
  const RunOptions& o = phase.options;
  if (o.fit_robot) {
    try {
      r.fit = analysis::fit_robot(phase.experiment.records, phase.experiment.alone_body_rms, sc,
                                  body_probe(sc, o.replication));
    } catch (const std::invalid_argument& e) {
      if (phase.experiment.diverged.empty()) throw;
      throw DivergedError(describe_diverged(phase.experiment.diverged) + "; so the robot could not be fitted (" +
                              e.what() + ")",
                          phase.experiment.diverged);
    }
    analysis::apply_fit(r.fit, r.scenario.robot);
    r.scenario.validate();
  }
  const Experiment robot = run_experiment(r.scenario, scenarios::make_agents(r.scenario, o.agents, partner), jobs,
                                          o.replication, {Condition::kHrp, Condition::kRobotAlone}, o.trial_done);
  r.experiment = phase.experiment;
  r.experiment.records.insert(r.experiment.records.end(), robot.records.begin(), robot.records.end());
  r.experiment.diverged.insert(r.experiment.diverged.end(), robot.diverged.begin(), robot.diverged.end());
  r.experiment.trials += robot.trials;

  r.analysis = analysis::analyse(r.experiment.records, r.scenario);
  analysis::RunInfo info;
  for (const auto& d : r.experiment.diverged) info.diverged_trials.push_back({d.trial, d.time, d.what});
  info.agents = o.agents == scenarios::AgentKind::kScripted ? "scripted" : "model";
  info.replication = o.replication;
  if (o.fit_robot) info.robot_fit = r.fit;
  r.analysis.summary.run = std::move(info);
  r.findings = analysis::check_findings(r.analysis.summary);
  return r;
}

Reproduction reproduce(const scenarios::Scenario& sc, const RunOptions& options) {
  return complete(human_phase(sc, options), sc, options.jobs, options.partner);
}

}  // namespace dyadsim::experiment
