// The robot partner's state machine as data: one static table of transitions
// {from, to, cause} (agents/machine.h). The Robot consults it for every transition it
// makes, and `dyadsim robot --dot` draws it from the same table, so the picture cannot
// drift from the code (Roche & Saint-Bauzel, "Statistical state machine model").
//
//   body ──fork ahead──► waiting ──start time──────────────────► leader
//                           │  └─human initiative same/other side─► follower ◄─┐
//                           │                      leader ──force held──┘  └─force held (switch side)
//   waiting / leader / follower ──choice over──► body
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "agents/machine.h"

namespace dyadsim::agents {

enum class RobotState { kBody, kWaiting, kLeader, kFollower };

// The robot's causes are among the agents' shared ones (machine.h).
using RobotCause = Cause;
using RobotTransition = Transition<RobotState>;

std::string_view to_string(RobotState s);  // "body", "waiting", "leader", "follower"

// Every transition the robot can make, in the order the docs list them.
std::span<const RobotTransition> robot_transitions();

// The state the table says `cause` leads to from `from`; throws std::logic_error for a
// pair it does not hold.
RobotState robot_transition(RobotState from, RobotCause cause);

// The table as a Graphviz digraph.
std::string robot_dot();

}  // namespace dyadsim::agents
