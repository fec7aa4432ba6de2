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

}  // namespace dyadsim::test
