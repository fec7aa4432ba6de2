#include "agents/machine.h"

namespace dyadsim::agents {

std::string_view to_string(Cause c) {
  switch (c) {
    case Cause::kStartTime: return "start time";
    case Cause::kChoiceOver: return "choice over";
    case Cause::kForkAhead: return "fork ahead";
    case Cause::kHumanInitiativeSameSide: return "human initiative same side";
    case Cause::kHumanInitiativeOtherSide: return "human initiative other side";
    case Cause::kForceHeld: return "force above threshold for hold time";
    case Cause::kChoiceAheadInformed: return "choice ahead, informed";
    case Cause::kChoiceAheadUninformed: return "choice ahead, no information";
    case Cause::kAloneInformed: return "alone, informed";
    case Cause::kAloneUninformed: return "alone, no information: own choice";
    case Cause::kPartnerInitiativeUninformed: return "partner initiative, no information";
    case Cause::kPartnerInitiativeOwnSide: return "partner initiative, own side";
    case Cause::kPartnerInitiativeOtherSide: return "partner initiative against own side: gives way";
    case Cause::kPartnerLeaningUninformed: return "no information: partner leaning";
    case Cause::kUninformedOwnChoice: return "no information: own choice";
    case Cause::kYieldedUnderForce: return "yielded under force";
  }
  return "?";
}

}  // namespace dyadsim::agents
