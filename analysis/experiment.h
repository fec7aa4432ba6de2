// The paper's experiment end to end: expand the protocol, run every trial (jobs at a
// time), extract and score each trial's choices in its worker, and analyse the sample.
#pragma once

#include <string>
#include <vector>

#include "analysis/summary.h"
#include "scenarios/scenario.h"
#include "scenarios/trial.h"

namespace dyadsim::analysis {

struct DivergedTrial {
  std::string trial;
  double time = 0.0;  // s
  std::string what;
};

struct Experiment {
  std::vector<ChoiceRecord> records;   // every recorded choice, in protocol order
  std::vector<DivergedTrial> diverged; // reported, never scored
  int trials = 0;
};

Experiment run_experiment(const scenarios::Scenario& sc, const scenarios::AgentFactory& agents, int jobs,
                          int replication = 0);

}  // namespace dyadsim::analysis
