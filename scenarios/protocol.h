// The paper's protocol, expanded into the list of trials it runs (Experimental
// protocols): per dyad six trials in order a) HRP×2, ALONE×2, HFOP×2 or b) HFOP×2,
// ALONE×2, HRP×2, drawn at random per dyad; the first trial of each condition is training,
// the second is analysed. Robot-alone trials follow the dyads.
//
// Recorded choices: the paper's counts (224 HFOP, 448 ALONE, 448 HRP, 1120 in all) count
// every choice of every trial, training included, once per independent unit: an HFOP
// trial is one unit (one shared cursor), an ALONE or HRP trial is two (two subjects, or
// two human-robot dyads, each with its own cursor): 7 × 2 × 16 = 224, 14 × 2 × 16 = 448.
#pragma once

#include <cstdint>
#include <vector>

#include "controllers/condition.h"
#include "scenarios/scenario.h"
#include "sim/random.h"

namespace dyadsim::scenarios {

struct TrialSpec {
  std::uint64_t seed = 0;     // the scenario seed
  int replication = 0;        // batch replication index (0 for a single experiment)
  int dyad = 0;               // dyad index; for ROBOT_ALONE, the robot run's index
  int session_index = 0;      // position in the dyad's session; robot runs: 0
  controllers::Condition condition = controllers::Condition::kHfop;
  int repetition = 0;         // 0 = first trial of its condition in the session
  bool training = false;      // the first trial of each condition (paper)
  char order = 'a';           // session order a or b; '-' for robot runs

  // Random streams of this trial: independent of every other trial's.
  sim::StreamKey key(sim::StreamPurpose purpose, std::uint32_t index = 0) const;
  // A short unique name, e.g. "d03-t2-HFOP" or "robot01".
  std::string name() const;
};

// Every trial of one experiment, in the order the sessions run them.
std::vector<TrialSpec> expand_protocol(const ProtocolParams& protocol, std::uint64_t seed,
                                       int replication = 0);

// The spec of a single trial run outside a protocol (dyad 0, an analysed repetition).
TrialSpec single_trial(std::uint64_t seed, controllers::Condition c);

// Independent cursors (units) recording choices in a trial of this condition.
int units_per_trial(controllers::Condition c);

struct ChoiceCounts {
  int hfop = 0, hrp = 0, alone = 0, robot_alone = 0;
  int humans_total() const { return hfop + hrp + alone; }
};
// Recorded choices of a protocol, training included (the paper's counting).
ChoiceCounts recorded_choices(const std::vector<TrialSpec>& trials, int choices_per_trial);

}  // namespace dyadsim::scenarios
