#include "agents/robot_machine.h"

#include <array>
#include <stdexcept>

namespace dyadsim::agents {

namespace {

using S = RobotState;
using C = RobotCause;

constexpr std::array<RobotTransition, 9> kTable{{
    {S::kBody, S::kWaiting, C::kForkAhead},
    {S::kWaiting, S::kLeader, C::kStartTime},
    {S::kWaiting, S::kFollower, C::kHumanInitiativeSameSide},
    {S::kWaiting, S::kFollower, C::kHumanInitiativeOtherSide},
    {S::kLeader, S::kFollower, C::kForceHeld},
    {S::kFollower, S::kFollower, C::kForceHeld},
    {S::kWaiting, S::kBody, C::kChoiceOver},
    {S::kLeader, S::kBody, C::kChoiceOver},
    {S::kFollower, S::kBody, C::kChoiceOver},
}};

}  // namespace

std::string_view to_string(RobotState s) {
  switch (s) {
    case S::kBody: return "body";
    case S::kWaiting: return "waiting";
    case S::kLeader: return "leader";
    case S::kFollower: return "follower";
  }
  return "?";
}

std::string_view to_string(RobotCause c) {
  switch (c) {
    case C::kForkAhead: return "fork ahead";
    case C::kStartTime: return "start time";
    case C::kHumanInitiativeSameSide: return "human initiative same side";
    case C::kHumanInitiativeOtherSide: return "human initiative other side";
    case C::kForceHeld: return "force above threshold for hold time";
    case C::kChoiceOver: return "choice over";
  }
  return "?";
}

std::span<const RobotTransition> robot_transitions() { return kTable; }

RobotState robot_transition(RobotState from, RobotCause cause) {
  for (const RobotTransition& t : kTable)
    if (t.from == from && t.cause == cause) return t.to;
  throw std::logic_error("robot state machine: no transition from '" + std::string(to_string(from)) +
                         "' on '" + std::string(to_string(cause)) + "'");
}

std::string robot_dot() {
  std::string out =
      "// The robot partner's state machine (Roche & Saint-Bauzel), from agents/robot_machine.cpp.\n"
      "digraph robot {\n"
      "  rankdir=LR;\n"
      "  node [shape=box, style=rounded];\n"
      "  start [shape=point];\n"
      "  start -> \"body\";\n";
  for (const RobotTransition& t : kTable) {
    out.append("  \"").append(to_string(t.from)).append("\" -> \"").append(to_string(t.to));
    out.append("\" [label=\"").append(to_string(t.cause)).append("\"];\n");
  }
  out += "}\n";
  return out;
}

}  // namespace dyadsim::agents
