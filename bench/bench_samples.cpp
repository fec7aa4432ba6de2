// Cost of writing a 120 s HFOP trial's samples as CSV (--samples): the formatting and the
// buffering, into a stream that keeps nothing, so the disk does not count. Compare it with BM_Trial120s/0/1 (the
// same trial, model agents, no samples) in the same run: issue 16 asks that --samples add
// at most 50 % to a trial.
#include <benchmark/benchmark.h>

#include <ostream>
#include <streambuf>

#include "scenarios/agent_factory.h"
#include "scenarios/trial.h"
#include "scenarios/trial_io.h"

namespace {

using namespace dyadsim;

// A stream that counts what it is given and keeps nothing: the writer's own cost.
struct CountingBuf : std::streambuf {
  std::size_t bytes = 0;
  std::streamsize xsputn(const char*, std::streamsize n) override { return bytes += n, n; }
  int_type overflow(int_type c) override { return ++bytes, c; }
};

void BM_SamplesCsv120s(benchmark::State& state) {
  const scenarios::Scenario sc;  // the paper's task: 120 s, 16 choices
  const scenarios::TrialLog log =
      scenarios::run_trial(sc, scenarios::single_trial(1, controllers::Condition::kHfop),
                           scenarios::make_agents(sc, scenarios::AgentKind::kModel), {.keep_samples = true});
  std::size_t bytes = 0;
  for (auto _ : state) {
    CountingBuf buf;
    std::ostream os(&buf);
    scenarios::write_samples_csv(log, os);
    bytes = buf.bytes;
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["MB"] = static_cast<double>(bytes) * 1e-6;
  state.SetLabel("HFOP, model agents, " + std::to_string(log.samples.size()) + " rows");
}

}  // namespace

BENCHMARK(BM_SamplesCsv120s)->Unit(benchmark::kMillisecond);
