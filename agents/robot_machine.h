// The robot partner's state machine as data: one static table of transitions
// {from, to, cause}. The Robot consults it for every transition it makes, and
// `dyadsim robot --dot` draws it from the same table, so the picture cannot drift from
// the code (Roche & Saint-Bauzel, "Statistical state machine model").
//
//   body ──fork ahead──► waiting ──start time──────────────────► leader
//                           │  └─human initiative same/other side─► follower ◄─┐
//                           │                      leader ──force held──┘  └─force held (switch side)
//   waiting / leader / follower ──choice over──► body
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace dyadsim::agents {

enum class RobotState { kBody, kWaiting, kLeader, kFollower };

enum class RobotCause {
  kForkAhead,                // the CHOICE starts: a fork is the CHOICE's straight part ahead on the screen
  kStartTime,                // the drawn start time came before any human initiative
  kHumanInitiativeSameSide,  // the cursor left its CHOICE-start position toward the robot's side
  kHumanInitiativeOtherSide, // ... toward the other side
  kForceHeld,                // the force condition held for hold_time_s: take the other side
  kChoiceOver,               // the branches have merged back and the fork is behind
};

struct RobotTransition {
  RobotState from;
  RobotState to;
  RobotCause cause;
};

std::string_view to_string(RobotState s);  // "body", "waiting", "leader", "follower"
std::string_view to_string(RobotCause c);  // "fork ahead", "start time", ...

// Every transition the robot can make, in the order the docs list them.
std::span<const RobotTransition> robot_transitions();

// The state the table says `cause` leads to from `from`. A pair the table does not hold is
// a broken invariant of the Robot (not bad input): throws std::logic_error naming it.
RobotState robot_transition(RobotState from, RobotCause cause);

// The table as a Graphviz digraph: one edge per row, labelled with its cause, and a point
// marking the initial state (body).
std::string robot_dot();

}  // namespace dyadsim::agents
