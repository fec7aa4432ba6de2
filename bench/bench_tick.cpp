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

// A gentle hand on every handle, so friction and coupling are active: 0.3 N·sin(k·1e-3) at
// tick k, handle i taking kShare[i] of it, turned on by a rotation each tick, so that no
// std::sin (1-2 % of a tick) is timed.
constexpr std::array<double, 4> kShare = {1.0, -1.0, 0.5, -0.5};
class GentleHand {
 public:
  double force() const { return 0.3 * sin_k_; }  // N, this tick's
  void next() {
    const double sin_next = sin_k_ * c_ + cos_k_ * s_;
    cos_k_ = cos_k_ * c_ - sin_k_ * s_;
    sin_k_ = sin_next;
  }

 private:
  const double c_ = std::cos(1e-3), s_ = std::sin(1e-3);
  double sin_k_ = 0.0, cos_k_ = 1.0;
};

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

// The same reference with the bodies moving: each sector driven by BM_Tick's hand (torque
// R_h·f), nothing else. ODE's own work depends on the state (the friction rows at their
// bounds or not), so this is the part of tick / bare that is ODE's and not ours.
void BM_BareWorldStepDriven(benchmark::State& state) {
  const controllers::Topology t = controllers::topology(condition_of(state));
  const sim::RigParams p;
  sim::OdeWorld world;
  const sim::WorldBodies w = sim::add_rig_bodies(world.id(), p, t.layout.handles, t.layout.objects);
  GentleHand hand;
  for (auto _ : state) {
    for (size_t i = 0; i < w.handles.size(); ++i)
      dBodyAddTorque(w.handles[i].sector, 0, 0, p.handle.handle_radius * kShare[i] * hand.force());
    for (int k = 0; k < p.substeps; ++k) dWorldStep(world.id(), p.physics_dt());
    hand.next();
  }
  state.SetLabel(std::string(controllers::to_string(t.condition)));
}

// The full tick: controller, held inputs, physics, canonical poses, sensors.
void BM_Tick(benchmark::State& state) {
  const sim::RigParams p;
  controllers::ClosedLoop loop(p, controllers::ControlParams{}, condition_of(state), {.seed = 1});
  GentleHand hand;
  for (auto _ : state) {
    const double f = hand.force();
    benchmark::DoNotOptimize(loop.tick({kShare[0] * f, kShare[1] * f, kShare[2] * f, kShare[3] * f}));
    hand.next();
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
