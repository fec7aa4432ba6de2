// The trial runner: task + rig + controllers + agents at the 1 kHz tick, and the log.
//
// Each tick: every agent observes (its screen, its cursor, its own handle and the force
// through it) and chooses a finger force; the closed loop applies them for the tick.
// Events record the task's structure (choice start, fork, end), every agent mode change,
// and a divergence if one happens. A diverged trial is reported, never scored.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "controllers/closed_loop.h"
#include "scenarios/protocol.h"
#include "scenarios/scenario.h"
#include "scenarios/screen.h"
#include "scenarios/task.h"
#include "sim/rig.h"

namespace dyadsim::scenarios {

// Builds the agent that holds handle h in this trial.
using AgentFactory = std::function<std::unique_ptr<agents::Agent>(
    const TrialSpec& spec, int handle, controllers::Role role)>;

// Scripted agents on every handle, for tests and probes (the human and robot models are
// make_agents', scenarios/agent_factory.h).
AgentFactory scripted_agents();

struct TrialSample {
  std::int64_t tick = 0;  // ticks done: this row is the state after tick `tick`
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
  double time = 0.0;          // s
  std::int64_t tick = 0;      // the tick nearest `time`: joins samples.csv's `tick`
  std::string kind;           // choice_start, fork, choice_end, mode, diverged, saturated
  int choice = -1;            // choice index, or -1
  int handle = -1;            // agent's handle, or -1
  std::string decision_type{};  // choice events: SAME, ONE, OPPO; else empty
  std::string from{}, to{};     // mode events: the agent's mode before and after; else empty
  std::string cause{};          // mode: why it changed (may be empty); diverged, saturated: the message
  // One line for people and tests: "SAME", "track->fork-highlight (cause)", the message.
  std::string detail() const;
};


struct TrialLog {
  TrialSpec spec;
  std::optional<Task> task;  // the trial's task (always set by run_trial)
  controllers::Topology topology;
  double dt = 0.001;      // s, the control tick
  double duration = 0.0;  // s simulated
  std::vector<TrialEvent> events;   // in time order
  std::vector<TrialSample> samples; // every tick, when asked for (with a sink: the chunk)
  std::size_t samples_kept = 0;     // every sample kept, those a sink took included
  sim::Diagnostics diagnostics;
  bool ok() const { return diagnostics.ok(); }
};

struct TrialOptions {
  bool keep_samples = false;
  double max_duration = -1.0;  // s: stop early (for quick looks and tests); < 0 = the whole trial
  // With keep_samples: the samples go to the sink in chunks of sink_rows (the log then
  // holds the chunk, which is cleared after the call) instead of piling up in the log, so
  // a trial written to a file needs no memory for its samples. The last chunk comes from
  // finish(). A runner with a sink cannot snapshot.
  std::function<void(const TrialLog&)> sample_sink{};
  std::size_t sink_rows = 4096;
};

// A whole trial: TrialRunner from the first tick to the last (or the divergence).
TrialLog run_trial(const Scenario& scenario, const TrialSpec& spec, const AgentFactory& agents,
                   const TrialOptions& options = {});

// A trial as it runs, one 1 kHz tick at a time. snapshot() captures all of it (rig,
// controller, every agent, the log so far) and restore() returns to it: the ticks after a
// restore are bit for bit those after the snapshot.
class TrialRunner {
 public:
  // The scenario and factory are used during construction only.
  TrialRunner(const Scenario& scenario, const TrialSpec& spec, const AgentFactory& agents,
              const TrialOptions& options = {});
  TrialRunner(const TrialRunner&) = delete;
  TrialRunner& operator=(const TrialRunner&) = delete;
  ~TrialRunner();

  // One tick. False (and nothing done) once every tick has run or the rig has diverged.
  bool step();
  bool done() const;
  double time() const;  // s, simulated so far
  const TrialLog& log() const { return log_; }  // samples so far; events come with finish()

  struct Snapshot;
  // Throws std::logic_error if an agent cannot be copied (Agent::clone).
  std::shared_ptr<const Snapshot> snapshot() const;
  void restore(const Snapshot& snapshot);

  // The finished log: task events, agent events and diagnostics. The runner is spent.
  TrialLog finish();

 private:
  TrialLog log_;
  std::unique_ptr<controllers::ClosedLoop> loop_;
  std::vector<TaskScreen> screens_;
  std::vector<std::unique_ptr<agents::Agent>> agents_;
  std::vector<std::string> modes_;
  std::vector<std::uint64_t> transitions_;
  std::vector<TrialEvent> agent_events_;
  double dt_ = 0.001;
  std::int64_t ticks_ = 0, tick_ = 0;
  bool keep_samples_ = false, diverged_ = false;
  std::function<void(const TrialLog&)> sink_;
  std::size_t sink_rows_ = 0;
  void flush_samples();
};

}  // namespace dyadsim::scenarios
