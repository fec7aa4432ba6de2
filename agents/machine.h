// The agents' decisions as data. Every agent with modes (the robot partner, the synthetic
// human) declares one static table of transitions {from, to, cause}; it consults the table
// for every change of mode, so a change the table does not hold is a bug, and the docs and
// `dyadsim robot --dot` / `dyadsim human --dot` draw the same table the code runs.
// The causes are one vocabulary for all agents, logged as such in events.csv: a cause that
// both agents share (start time, choice over) is the same enumerator.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dyadsim::agents {

enum class Cause {
  // Shared by the robot and the human.
  kStartTime,    // its drawn start time came before any partner initiative
  kChoiceOver,   // the branches have merged back and the fork is behind
  // The robot partner (agents/robot.h).
  kForkAhead,                 // the CHOICE starts: a fork is the CHOICE's straight part ahead
  kHumanInitiativeSameSide,   // the cursor left its CHOICE-start position toward the robot's side
  kHumanInitiativeOtherSide,  // ... toward the other side
  kForceHeld,                 // the force condition held for hold_time: take the other side
  // The synthetic human (agents/human.h).
  kChoiceAheadInformed,          // the CHOICE starts and its screen highlights a branch
  kChoiceAheadUninformed,        // ... and highlights none
  kAloneInformed,                // told it is alone: tracks its highlighted branch
  kAloneUninformed,              // told it is alone, no highlight: tracks a branch of its own choice
  kPartnerInitiativeUninformed,  // the partner's estimated goal left the centre; it had no side
  kPartnerInitiativeOwnSide,     // ... toward its own side
  kPartnerInitiativeOtherSide,   // ... toward the other side: it gives way
  kPartnerLeaningUninformed,     // no information: at its start time it feels the partner lean to a side
  kUninformedOwnChoice,          // no information, nobody moved: at its start time it picks a side
  kYieldedUnderForce,            // conflict: pushed hard for its yield time, the cursor not coming
};

std::string_view to_string(Cause c);  // "start time", "choice over", ...

template <class State>
struct Transition {
  State from;
  State to;
  Cause cause;
};

// The state the table says `cause` leads to from `from`. A pair the table does not hold is
// a broken invariant of the agent (not bad input): throws std::logic_error naming it.
template <class State>
State next_state(std::span<const Transition<State>> table, std::string_view agent, State from, Cause cause) {
  for (const Transition<State>& t : table)
    if (t.from == from && t.cause == cause) return t.to;
  throw std::logic_error(std::string(agent) + " state machine: no transition from '" + std::string(to_string(from)) +
                         "' on '" + std::string(to_string(cause)) + "'");
}

// The table as a Graphviz digraph: one edge per row, labelled with its cause, and a point
// marking the initial state.
template <class State>
std::string machine_dot(std::span<const Transition<State>> table, std::string_view name, std::string_view comment,
                        State initial) {
  std::string out = "// " + std::string(comment) + "\ndigraph " + std::string(name) +
                    " {\n  rankdir=LR;\n  node [shape=box, style=rounded];\n  start [shape=point];\n"
                    "  start -> \"" + std::string(to_string(initial)) + "\";\n";
  for (const Transition<State>& t : table) {
    out.append("  \"").append(to_string(t.from)).append("\" -> \"").append(to_string(t.to));
    out.append("\" [label=\"").append(to_string(t.cause)).append("\"];\n");
  }
  out += "}\n";
  return out;
}

}  // namespace dyadsim::agents
