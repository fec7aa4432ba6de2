// Scenario builders shared by the tests that run trials.
#pragma once

#include "scenarios/scenario.h"

namespace dyadsim::test {

// A 25 s trial holding exactly one choice of each decision type (balanced scheme).
inline scenarios::Scenario short_scenario() {
  scenarios::Scenario s;
  s.task.trial_duration = 25.0;
  s.task.choices_per_trial = 3;
  return s;
}

// The smallest replication the robot fit reliably has data for (smoke.yaml's shape): two
// dyads, four choices a trial of which two SAME, so four HFOP SAME leaders where it needs two.
inline scenarios::Scenario robot_fit_scenario() {
  scenarios::Scenario s = short_scenario();
  s.protocol.dyads = 2;
  s.protocol.robot_alone_trials = 1;
  s.task.choices_per_trial = 4;
  s.task.decision_weights = {2.0, 1.0, 1.0};
  return s;
}

}  // namespace dyadsim::test
