// Cost of one replication of the paper's experiment (default scenario, one core): its
// trials (simulation and per-trial scoring), against the analysis of their choices
// (predictors' grid search, performance, t-tests, dominance, findings) in the same run.
#include <benchmark/benchmark.h>

#include "experiment/experiment.h"
#include "scenarios/agent_factory.h"

namespace {

using namespace dyadsim;

void BM_ReplicationTrials(benchmark::State& state) {
  const scenarios::Scenario sc;
  const auto agents = scenarios::make_agents(sc, scenarios::AgentKind::kModel);
  int trials = 0;
  for (auto _ : state) {
    const experiment::Experiment e = experiment::run_experiment(sc, agents, 1);
    trials = e.trials;
    benchmark::DoNotOptimize(e.records.data());
  }
  state.counters["trials"] = trials;
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * trials, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * trials * sc.task.trial_duration, benchmark::Counter::kIsRate);
}

void BM_ReplicationAnalysis(benchmark::State& state) {
  const scenarios::Scenario sc;
  const experiment::Experiment e =
      experiment::run_experiment(sc, scenarios::make_agents(sc, scenarios::AgentKind::kModel), 2);
  for (auto _ : state) {
    std::vector<analysis::ChoiceRecord> records = e.records;
    const analysis::Analysis a = analysis::analyse(records, sc);
    benchmark::DoNotOptimize(a.summary.t_tests.size());
  }
  state.counters["choices"] = static_cast<double>(e.records.size());
}

}  // namespace

BENCHMARK(BM_ReplicationTrials)->Iterations(2)->Unit(benchmark::kSecond);
BENCHMARK(BM_ReplicationAnalysis)->Unit(benchmark::kMillisecond);
