#include "agents/scripted.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dyadsim::agents {

void ScriptedParams::validate() const {
  if (!(std::isfinite(stiffness) && stiffness > 0))
    throw std::invalid_argument("scripted.stiffness = " + std::to_string(stiffness) + ": must be > 0");
  if (!(std::isfinite(damping) && damping >= 0))
    throw std::invalid_argument("scripted.damping = " + std::to_string(damping) + ": must be >= 0");
  if (!(std::isfinite(lead) && lead >= 0))
    throw std::invalid_argument("scripted.lead = " + std::to_string(lead) + ": must be >= 0");
}

ScriptedAgent::ScriptedAgent(const ScriptedParams& p) : p_(p) { p_.validate(); }

double ScriptedAgent::target(const Screen& screen, double t) const {
  const PathSample s = screen.path(t);
  if (!s.forked) return s.centre;
  Side side = screen.highlight(t);
  if (side == Side::kNone) side = p_.default_side;
  return side == Side::kLeft ? s.left : s.right;
}

double ScriptedAgent::act(const Observation& obs) {
  const double t_aim = obs.time + p_.lead;
  const PathSample s = obs.screen->path(t_aim);
  mode_ = s.forked ? (obs.screen->highlight(t_aim) == Side::kNone ? "fork-default" : "fork-highlight") : "track";
  const double x = target(*obs.screen, t_aim);
  return p_.stiffness * (x - obs.hand_position) - p_.damping * obs.hand_velocity;
}

}  // namespace dyadsim::agents
