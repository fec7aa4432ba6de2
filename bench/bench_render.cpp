// Frames per second of the subject display: drawn (display model, OSMesa/llvmpipe draw,
// read back) and drawn + PNG-encoded in memory (libpng level 1, filter NONE; no disk
// I/O), at 320×240 and 640×480. One panel with the overlay (and, for comparison, HRP
// side by side at 640×480), over the first 12 s of an HRP trial (a fork included),
// cycling through its 30 fps frame times.
#include <benchmark/benchmark.h>

#include "render/render.h"

namespace {

using namespace dyadsim;

struct Trial {
  scenarios::Scenario scenario;
  scenarios::TrialSpec spec = scenarios::single_trial(1, controllers::Condition::kHrp);
  scenarios::TrialLog log =
      scenarios::run_trial(scenario, spec, scenarios::scripted_agents(), {.keep_samples = true, .max_duration = 12.0});
  scenarios::Task task = scenarios::Task::generate(scenario.task, spec.key(sim::StreamPurpose::kTask));
};

const Trial& trial() {
  static const Trial t;
  return t;
}

void BM_RenderFrame(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const bool encode = state.range(2) != 0;
  render::RenderRequest request;
  request.side_by_side = state.range(3) != 0;
  request.params.width = width;
  request.params.height = height;
  const render::TrialRenderer renderer(trial().task, trial().log, request);
  const auto context = render::make_osmesa_context(width, height);
  const std::vector<double>& times = renderer.times();
  render::Image frame;
  std::size_t i = 0, bytes = 0;
  for (auto _ : state) {
    render::draw_frame(*context, renderer.compose(times[i++ % times.size()]), frame);
    if (encode) {
      const std::vector<std::uint8_t> png = render::encode_png(frame);
      bytes += png.size();
      benchmark::DoNotOptimize(png.data());
    }
    benchmark::DoNotOptimize(frame.rgb.data());
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  if (encode) state.counters["png_kB"] = static_cast<double>(bytes) / 1e3 / static_cast<double>(state.iterations());
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) + (request.side_by_side ? " side-by-side" : "") +
                 (encode ? " draw+png" : " draw"));
}

}  // namespace

BENCHMARK(BM_RenderFrame)
    ->Args({320, 240, 0, 0})
    ->Args({320, 240, 1, 0})
    ->Args({640, 480, 0, 0})
    ->Args({640, 480, 1, 0})
    ->Args({640, 480, 0, 1})
    ->Args({640, 480, 1, 1})
    ->Unit(benchmark::kMicrosecond);
