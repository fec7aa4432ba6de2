// Rig characterization, as a designer would do on the bench before an experiment:
// scripted forces at the handle tips (no agents), the response recorded, and the
// properties that matter fitted from it: effective mass felt at the handle, stability,
// and, for two handles pushed against each other, how rigid their coupling is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controllers/closed_loop.h"

namespace dyadsim::controllers {

enum class ProbeSignal {
  kStep,   // F from t = 0
  kRamp,   // 0 → F linearly over the duration
  kSweep,  // F sin(2π f(t) t), f from sweep_start_hz to sweep_end_hz (linear chirp)
};

struct ProbeSpec {
  Condition condition = Condition::kAlone;
  ProbeSignal signal = ProbeSignal::kStep;
  double force = 0.5;       // N, finite, |F| <= 10
  double duration = 0.3;    // s, (0, 600]: forcing time
  double tail = 0.2;        // s, [0.05, 60]: free response after the forcing, for stability
  int handle = 0;           // the pushed handle, [0, handles)
  bool opposing = false;    // also push the other handle of its group with −F
  double sweep_start_hz = 1.0;   // Hz, > 0
  double sweep_end_hz = 50.0;    // Hz, > 0
  double settle = 0.05;     // s, [0, duration): start of the mass fit window
  std::uint64_t seed = 1;   // force-sensor noise
  void validate(const Topology& t) const;  // throws std::invalid_argument naming the option
};

struct ProbeSample {
  double time = 0.0;  // s
  std::array<sim::HandleTruth, sim::kMaxHandles> handles{};
  std::array<sim::ObjectTruth, sim::kMaxObjects> objects{};
};

struct ProbeResult {
  Topology topology;
  std::vector<ProbeSample> samples;  // one per control tick, forcing then tail
  // Step, one direction: (F − friction at the tips) / fitted acceleration of the pushed
  // handle's group; expected = object + reflected handle and rotor inertias.
  std::optional<double> effective_mass;           // kg
  std::optional<double> expected_effective_mass;  // kg
  // The free response after the forcing dies out (or stays within two encoder steps).
  bool stable = false;
  // Opposing forces in a two-handle group.
  std::optional<double> max_handle_mismatch;    // m, over the forcing
  std::optional<double> final_handle_mismatch;  // m, at the end of the forcing
  std::optional<double> coupling_stiffness;     // N/m, F / max mismatch
  sim::Diagnostics diagnostics;
};

ProbeResult run_probe(const sim::RigParams& rig, const ControlParams& control, const ProbeSpec& spec);

// Writes the samples as CSV: time_s, then per handle and object its columns (docs/data.md).
void write_probe_csv(const ProbeResult& r, std::ostream& os);

}  // namespace dyadsim::controllers
