// Runs many trials, `jobs` at a time, and hands each finished log to a consumer that
// turns it into a compact result (so no trial's 1 kHz samples outlive its worker).
// Results come back in the order of the trial list, whatever the number of jobs: every
// trial draws only from its own random streams, so the output is identical for any jobs.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/trial.h"
#include "sim/parallel.h"

namespace dyadsim::scenarios {

template <class Result>
std::vector<Result> run_trials(const Scenario& sc, const std::vector<TrialSpec>& trials, const AgentFactory& agents,
                               const TrialOptions& options, int jobs,
                               const std::function<Result(const TrialLog&)>& consume) {
  std::vector<std::optional<Result>> out(trials.size());
  sim::parallel_for(trials.size(), jobs,
                    [&](size_t i) { out[i].emplace(consume(run_trial(sc, trials[i], agents, options))); });
  std::vector<Result> results;
  results.reserve(out.size());
  for (auto& r : out) results.push_back(std::move(*r));
  return results;
}

}  // namespace dyadsim::scenarios
