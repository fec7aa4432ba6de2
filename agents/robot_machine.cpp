#include "agents/robot_machine.h"

#include <array>

namespace dyadsim::agents {

namespace {

using S = RobotState;
using C = Cause;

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

std::span<const RobotTransition> robot_transitions() { return kTable; }

RobotState robot_transition(RobotState from, RobotCause cause) {
  return next_state<RobotState>(kTable, "robot", from, cause);
}

std::string robot_dot() {
  return machine_dot<RobotState>(kTable, "robot",
                                 "The robot partner's state machine (Roche & Saint-Bauzel), from agents/robot_machine.cpp.",
                                 S::kBody);
}

}  // namespace dyadsim::agents
