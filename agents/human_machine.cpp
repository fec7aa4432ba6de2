#include "agents/human_machine.h"

#include <array>

namespace dyadsim::agents {

namespace {

using S = HumanState;
using C = Cause;

constexpr std::array<HumanTransition, 17> kTable{{
    {S::kTrack, S::kWaiting, C::kChoiceAheadInformed},
    {S::kTrack, S::kWaiting, C::kChoiceAheadUninformed},
    {S::kTrack, S::kTrackingBranch, C::kAloneInformed},
    {S::kTrack, S::kTrackingBranch, C::kAloneUninformed},
    {S::kWaiting, S::kFollowing, C::kPartnerInitiativeUninformed},
    {S::kWaiting, S::kFollowing, C::kPartnerLeaningUninformed},
    {S::kWaiting, S::kFollowing, C::kPartnerInitiativeOwnSide},
    {S::kWaiting, S::kFollowing, C::kPartnerInitiativeOtherSide},
    {S::kWaiting, S::kLeading, C::kStartTime},
    {S::kWaiting, S::kLeading, C::kUninformedOwnChoice},
    {S::kLeading, S::kFollowing, C::kPartnerInitiativeOtherSide},
    {S::kLeading, S::kDone, C::kYieldedUnderForce},
    {S::kFollowing, S::kDone, C::kYieldedUnderForce},
    {S::kLeading, S::kTrack, C::kChoiceOver},
    {S::kFollowing, S::kTrack, C::kChoiceOver},
    {S::kDone, S::kTrack, C::kChoiceOver},
    {S::kTrackingBranch, S::kTrack, C::kChoiceOver},
}};

}  // namespace

std::string_view to_string(HumanState s) {
  switch (s) {
    case S::kTrack: return "track";
    case S::kWaiting: return "waiting";
    case S::kLeading: return "leading";
    case S::kFollowing: return "following";
    case S::kDone: return "done";
    case S::kTrackingBranch: return "tracking branch";
  }
  return "?";
}

std::span<const HumanTransition> human_transitions() { return kTable; }

HumanState human_transition(HumanState from, Cause cause) { return next_state<HumanState>(kTable, "human", from, cause); }

std::string human_dot() {
  return machine_dot<HumanState>(kTable, "human", "The synthetic human's decision table, from agents/human_machine.cpp.",
                                 S::kTrack);
}

}  // namespace dyadsim::agents
