// Cost of a whole 120 s trial with scripted agents (task, screens, agents, closed loop,
// event log), per condition. Compare its per-tick cost with BM_Tick from bench_tick.cpp in
// the same run: the runner's own overhead is the difference (target ≤ 20 %).
#include <benchmark/benchmark.h>

#include "scenarios/trial.h"

namespace {

using namespace dyadsim;

void BM_Trial120s(benchmark::State& state) {
  const auto c = controllers::kAllConditions[static_cast<size_t>(state.range(0))];
  const scenarios::Scenario sc;  // the paper's task: 120 s, 16 choices
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const scenarios::TrialLog log = scenarios::run_trial(sc, scenarios::single_trial(seed++, c), scenarios::scripted_agents());
    benchmark::DoNotOptimize(log.events.data());
  }
  const double ticks = sc.task.trial_duration / sc.rig.control_dt;
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * sc.task.trial_duration, benchmark::Counter::kIsRate);
  state.counters["per_tick_ns"] = benchmark::Counter(static_cast<double>(state.iterations()) * ticks * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(controllers::to_string(c)));
}

}  // namespace

BENCHMARK(BM_Trial120s)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
