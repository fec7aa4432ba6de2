// Who holds each handle in a trial of a scenario: synthetic humans on the human handles,
// each the same person (traits) in every trial of its dyad; the robot partner on the
// robot handles.
#pragma once

#include "scenarios/scenario.h"
#include "scenarios/trial.h"

namespace dyadsim::scenarios {

enum class AgentKind { kModel, kScripted };

// kModel: synthetic humans from scenario.humans and the robot partner from
// scenario.robot. kScripted: scripted agents everywhere.
AgentFactory make_agents(const Scenario& scenario, AgentKind kind = AgentKind::kModel);

// The traits of subject `subject` (0 or 1) of a dyad: the same in every trial.
agents::HumanTraits subject_traits(const Scenario& scenario, int replication, int dyad, int subject);

}  // namespace dyadsim::scenarios
