// Cost of one 1 ms control tick per condition (physics + sensors + controller), against
// the reference in the same run: a bare dWorldStep of the very same bodies and rows (the
// lean rig of sim/ode_world.h: two rows per handle, none per object).
// Report the ratio tick / bare (target ≤ 1.2) and the real-time factor; BM_BareWorldStepDriven
// shows how much of that ratio is ODE's own work on moving bodies.
//
//   build/bench/dyadsim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "controllers/closed_loop.h"
#include "sim/ode_world.h"

namespace {

using namespace dyadsim;

controllers::Condition condition_of(const benchmark::State& state) {
  return controllers::kAllConditions[static_cast<size_t>(state.range(0))];
}

// The reference: the same world as the rig builds, stepped with nothing else.
void BM_BareWorldStep(benchmark::State& state) {
  const controllers::Topology t = controllers::topology(condition_of(state));
  const sim::RigParams p;
  sim::OdeWorld world;
  sim::add_rig_bodies(world.id(), p, t.layout.handles, t.layout.objects);
  for (auto _ : state)
    for (int s = 0; s < p.substeps; ++s) dWorldStep(world.id(), p.physics_dt());
  state.counters["rows"] = t.layout.handles * sim::handle_rows(p.handle) + t.layout.objects * sim::kObjectRows;
  state.SetLabel(std::string(controllers::to_string(t.condition)));
}

// The same reference with the bodies moving: each sector driven by BM_Tick's finger forces
// (torque R_h·f), nothing else. ODE's own work depends on the state (the friction rows at
// their bounds or not), so this is the part of tick / bare that is ODE's and not ours.
void BM_BareWorldStepDriven(benchmark::State& state) {
  const controllers::Topology t = controllers::topology(condition_of(state));
  const sim::RigParams p;
  sim::OdeWorld world;
  const sim::WorldBodies w = sim::add_rig_bodies(world.id(), p, t.layout.handles, t.layout.objects);
  const double c = std::cos(1e-3), s = std::sin(1e-3);
  const std::array<double, 4> share = {1.0, -1.0, 0.5, -0.5};  // as BM_Tick's {f, -f, f/2, -f/2}
  double sin_k = 0.0, cos_k = 1.0;
  for (auto _ : state) {
    const double f = 0.3 * sin_k;
    for (size_t i = 0; i < w.handles.size(); ++i)
      dBodyAddTorque(w.handles[i].sector, 0, 0, p.handle.handle_radius * share[i] * f);
    for (int k = 0; k < p.substeps; ++k) dWorldStep(world.id(), p.physics_dt());
    const double next = sin_k * c + cos_k * s;
    cos_k = cos_k * c - sin_k * s;
    sin_k = next;
  }
  state.SetLabel(std::string(controllers::to_string(t.condition)));
}

// The full tick: controller, held inputs, physics, canonical poses, sensors.
void BM_Tick(benchmark::State& state) {
  const sim::RigParams p;
  controllers::ClosedLoop loop(p, controllers::ControlParams{}, condition_of(state), {.seed = 1});
  // A gentle hand on every handle, so friction and coupling are active: 0.3 N·sin(k·1e-3),
  // turned on by a rotation each tick, so that no std::sin (1-2 % of a tick) is timed.
  const double c = std::cos(1e-3), s = std::sin(1e-3);
  double sin_k = 0.0, cos_k = 1.0;
  for (auto _ : state) {
    const double f = 0.3 * sin_k;
    benchmark::DoNotOptimize(loop.tick({f, -f, 0.5 * f, -0.5 * f}));
    const double next = sin_k * c + cos_k * s;
    cos_k = cos_k * c - sin_k * s;
    sin_k = next;
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * p.control_dt, benchmark::Counter::kIsRate);
  state.SetLabel(std::string(controllers::to_string(loop.topology().condition)));
}

}  // namespace

// Interleaved per condition so each pair is measured close in time (the VM's speed drifts):
// benchmarks run in the order they are registered.
namespace {
const bool kRegistered = [] {
  for (int c = 0; c < static_cast<int>(dyadsim::controllers::kAllConditions.size()); ++c) {
    benchmark::RegisterBenchmark("BM_BareWorldStep", BM_BareWorldStep)->Arg(c);
    benchmark::RegisterBenchmark("BM_BareWorldStepDriven", BM_BareWorldStepDriven)->Arg(c);
    benchmark::RegisterBenchmark("BM_Tick", BM_Tick)->Arg(c);
  }
  return true;
}();
}  // namespace
