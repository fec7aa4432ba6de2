// The trial runner: task + rig + controllers + agents at the 1 kHz tick, and the log.
//
// Each tick: every agent observes (its screen, its cursor, its own handle and the force
// through it) and chooses a finger force; the closed loop applies them for the tick.
// Events record the task's structure (choice start, fork, end), every agent mode change,
// and a divergence if one happens. A diverged trial is reported, never scored.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "scenarios/protocol.h"
#include "scenarios/scenario.h"
#include "scenarios/task.h"
#include "sim/rig.h"

namespace dyadsim::scenarios {

// Builds the agent that holds handle h in this trial.
using AgentFactory = std::function<std::unique_ptr<agents::Agent>(
    const TrialSpec& spec, int handle, controllers::Role role)>;

// Until the synthetic humans and the robot exist: scripted agents on every handle.
AgentFactory scripted_agents();

struct TrialSample {
  double time = 0.0;  // s, end of the tick
  std::array<double, sim::kMaxHandles> position{};      // m, handle tip (truth)
  std::array<double, sim::kMaxHandles> velocity{};      // m/s
  std::array<double, sim::kMaxHandles> finger_force{};  // N, applied by the agent
  std::array<double, sim::kMaxHandles> sensed_force{};  // N, force-sensor reading
  std::array<double, sim::kMaxHandles> motor_torque{};  // N·m, applied
  std::array<double, sim::kMaxHandles> cursor{};        // m, what that handle's holder sees
  std::array<double, sim::kMaxHandles> cursor_velocity{};  // m/s, of that cursor's object
  PathPoint path;                                       // the path at the cursor row
  std::array<Highlight, sim::kMaxHandles> highlight{};  // what each holder's screen highlights
};

struct TrialEvent {
  double time = 0.0;    // s
  std::string kind;     // choice_start, fork, choice_end, mode, diverged, saturated
  int choice = -1;      // choice index, or -1
  int handle = -1;      // agent's handle, or -1
  std::string detail;   // e.g. "SAME", "track->fork-highlight", a divergence message
};

struct TrialLog {
  TrialSpec spec;
  std::optional<Task> task;  // the trial's task (always set by run_trial)
  controllers::Topology topology;
  double duration = 0.0;  // s simulated
  std::vector<TrialEvent> events;   // in time order
  std::vector<TrialSample> samples; // every tick, when asked for
  sim::Diagnostics diagnostics;
  bool ok() const { return diagnostics.ok(); }
};

struct TrialOptions {
  bool keep_samples = false;
  double max_duration = -1.0;  // s: stop early (for quick looks and tests); < 0 = the whole trial
};

TrialLog run_trial(const Scenario& scenario, const TrialSpec& spec, const AgentFactory& agents,
                   const TrialOptions& options = {});

}  // namespace dyadsim::scenarios
