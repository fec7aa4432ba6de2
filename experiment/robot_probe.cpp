#include "experiment/robot_probe.h"

#include <stdexcept>
#include <string>

#include "scenarios/agent_factory.h"
#include "scenarios/protocol.h"

namespace dyadsim::experiment {

namespace {
constexpr double kBodyProbeDuration = 30.0;  // s, a robot-alone BODY run
}  // namespace

double robot_body_rms(const scenarios::Scenario& sc, double body_stiffness, int replication) {
  scenarios::Scenario probe = sc;
  probe.task.choices_per_trial = 0;
  probe.task.trial_duration = kBodyProbeDuration;
  probe.robot.body_stiffness = body_stiffness;
  scenarios::TrialSpec spec = scenarios::single_trial(sc.seed, controllers::Condition::kRobotAlone);
  spec.replication = replication;
  const scenarios::TrialLog log =
      scenarios::run_trial(probe, spec, scenarios::make_agents(probe, scenarios::AgentKind::kModel), {.keep_samples = true});
  if (!log.ok())
    throw std::invalid_argument("robot fit: the robot alone diverged tracking BODY at robot.body_stiffness = " +
                                std::to_string(body_stiffness) + " (" + log.diagnostics.what + ")");
  return analysis::body_tracking_rms(log).at(0);
}

analysis::BodyProbe body_probe(const scenarios::Scenario& sc, int replication) {
  return [sc, replication](double body_stiffness) { return robot_body_rms(sc, body_stiffness, replication); };
}

}  // namespace dyadsim::experiment
