// The interface every agent (synthetic person, robot partner, scripted probe) implements:
// an observation holding only what that subject could perceive, mapped to the force its
// finger (or the robot's simulated finger) applies at its handle tip. Agents never touch
// physical state; the trial runner applies their force.
//
// The screen is an interface defined here and implemented by scenarios/ over the task,
// so agents depend on nothing above controllers/ and cannot reach the partner's
// information: a Screen shows one subject's display only.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>

namespace dyadsim::agents {

// A side of the fork: the one type for a highlight, a target, a choice made (every folder
// above agents/ uses it). The screen axis points right.
enum class Side { kNone, kLeft, kRight };
// −1 left, +1 right, 0 none: the side as a direction along the screen axis (also its code in
// the CSV files).
constexpr double sign(Side s) { return s == Side::kRight ? 1.0 : s == Side::kLeft ? -1.0 : 0.0; }
constexpr Side other(Side s) { return s == Side::kLeft ? Side::kRight : s == Side::kRight ? Side::kLeft : Side::kNone; }
// The side of the centre line a position is on (kNone exactly on it).
constexpr Side side_of(double x) { return x > 0 ? Side::kRight : x < 0 ? Side::kLeft : Side::kNone; }

// The CHOICE's timing, as the subjects were told it and as the task draws it (paper: "a
// straight line lasting one second, followed by a fork"). The task owns it
// (scenarios/task.h, task.choice_straight and task.fork_transition); every screen passes it on.
struct ChoiceGeometry {
  double straight = 1.0;         // s: the centre line from the CHOICE start to the fork
  double fork_transition = 0.2;  // s: the branches open from the centre to ∓X_MAX
};

// The path as drawn at one screen row.
struct PathSample {
  double centre = 0.0;  // m, the path when not forked
  double left = 0.0;    // m, the left branch (== centre when not forked)
  double right = 0.0;   // m, the right branch
  bool forked = false;
};

// One subject's monitor. Time t names a row: the row that reaches the cursor at t.
// Rows ahead of the cursor, up to the preview horizon, are on the screen already.
class Screen {
 public:
  virtual ~Screen() = default;
  virtual double now() const = 0;              // s, the current time
  virtual double preview_horizon() const = 0;  // s, how far ahead the screen shows
  // The path at row t, for t in [now − history, now + preview_horizon]; rows beyond the
  // horizon are not visible and read as the horizon row.
  virtual PathSample path(double t) const = 0;
  // The branch this subject's screen highlights at row t (kNone when nothing is).
  virtual Side highlight(double t) const = 0;
  virtual ChoiceGeometry choice_geometry() const = 0;
};

struct Observation {
  double time = 0.0;           // s
  double cursor = 0.0;         // m, the cursor on this subject's screen
  double hand_position = 0.0;  // m, own handle tip (proprioception)
  double hand_velocity = 0.0;  // m/s
  double handle_force = 0.0;   // N, the force sensor between finger and handle
  const Screen* screen = nullptr;
};

class Agent {
 public:
  virtual ~Agent() = default;
  // The finger force (N, + = rightward) for the coming control tick.
  virtual double act(const Observation& obs) = 0;
  // A short name of the agent's current mode ("" if it has none); the runner logs every
  // change as an event, with the cause of the last transition.
  virtual std::string_view mode() const { return {}; }
  virtual std::string_view transition_cause() const { return {}; }
  // How many transitions so far: a transition that keeps the mode (a follower switching
  // side) is logged too. Agents without one report only mode changes.
  virtual std::uint64_t transitions() const { return 0; }
  // The agent's whole state, as a copy that acts from here on exactly as this one would
  // (its random stream included): how a trial is snapshotted (scenarios/trial.h). An agent
  // that cannot be copied returns nullptr, and a snapshot of its trial is refused.
  virtual std::unique_ptr<Agent> clone() const { return nullptr; }
};

}  // namespace dyadsim::agents
