// Cost of a whole 120 s trial (task, screens, agents, closed loop, event log), per
// condition, with scripted agents and with the model agents (synthetic humans, robot).
// Compare its per-tick cost with BM_Tick from bench_tick.cpp in the same run: scripted, the
// difference is the runner's own overhead (target ≤ 20 %); model minus scripted is what
// the agents cost (target ≤ 25 %).
#include <benchmark/benchmark.h>

#include "scenarios/agent_factory.h"
#include "scenarios/trial.h"

namespace {

using namespace dyadsim;

void BM_Trial120s(benchmark::State& state) {
  const auto c = controllers::kAllConditions[static_cast<size_t>(state.range(0))];
  const bool model = state.range(1) == 1;  // synthetic humans and the robot, or scripted agents
  const scenarios::Scenario sc;  // the paper's task: 120 s, 16 choices
  const auto agents = scenarios::make_agents(sc, model ? scenarios::AgentKind::kModel : scenarios::AgentKind::kScripted);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const scenarios::TrialLog log = scenarios::run_trial(sc, scenarios::single_trial(seed++, c), agents);
    benchmark::DoNotOptimize(log.events.data());
  }
  const double ticks = sc.task.trial_duration / sc.rig.control_dt;
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * sc.task.trial_duration, benchmark::Counter::kIsRate);
  state.counters["per_tick_ns"] = benchmark::Counter(static_cast<double>(state.iterations()) * ticks * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(controllers::to_string(c)) + (model ? " model agents" : " scripted agents"));
}

}  // namespace

BENCHMARK(BM_Trial120s)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);
