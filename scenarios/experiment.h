// Runs many trials, `jobs` at a time, and hands each finished log to a consumer that
// turns it into a compact result (so no trial's 1 kHz samples outlive its worker).
// Results come back in the order of the trial list, whatever the number of jobs: every
// trial draws only from its own random streams, so the output is identical for any jobs.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/trial.h"

namespace dyadsim::scenarios {

template <class Result>
std::vector<Result> run_trials(const Scenario& sc, const std::vector<TrialSpec>& trials, const AgentFactory& agents,
                               const TrialOptions& options, int jobs,
                               const std::function<Result(const TrialLog&)>& consume) {
  std::vector<std::optional<Result>> out(trials.size());
  std::vector<std::exception_ptr> errors(trials.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < trials.size(); i = next++) {
      try {
        out[i].emplace(consume(run_trial(sc, trials[i], agents, options)));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);  // the first failing trial, in list order
  std::vector<Result> results;
  results.reserve(out.size());
  for (auto& r : out) results.push_back(std::move(*r));
  return results;
}

}  // namespace dyadsim::scenarios
