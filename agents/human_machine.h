// The synthetic human's decision as data: its modes and the one table of transitions
// {from, to, cause} it consults for every change (agents/machine.h, shared with the robot).
//
//   track ──choice ahead (informed / no information)──► waiting
//   track ──alone (informed / no information)─────────► tracking branch
//   waiting ──partner initiative (no information / own side / other side)──► following
//   waiting ──no information: partner leaning (at its start time)──────────► following
//   waiting ──start time / no information: own choice─► leading
//   leading ──partner initiative, other side, begun first (change of mind)──► following
//   leading, following ──yielded under force──► done
//   leading / following / done / tracking branch ──choice over──► track
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "agents/machine.h"

namespace dyadsim::agents {

enum class HumanState { kTrack, kWaiting, kLeading, kFollowing, kDone, kTrackingBranch };

using HumanTransition = Transition<HumanState>;

// "track", "waiting", "leading", "following", "done", "tracking branch"
std::string_view to_string(HumanState s);

std::span<const HumanTransition> human_transitions();

// The state the table says `cause` leads to from `from`; throws std::logic_error for a
// pair it does not hold.
HumanState human_transition(HumanState from, Cause cause);

// The table as a Graphviz digraph (`dyadsim human --dot`).
std::string human_dot();

}  // namespace dyadsim::agents
