// The rig: N handles and M virtual objects in one ODE world, stepped at the control
// period with held inputs. The Rig knows nothing of conditions, agents or tasks: the
// controllers decide which handle is coupled to which object.
//
// Model (per handle):
//   rotor (J_r) ──cable (k, c)── sector + handle (J_s) ◄── finger force at the tip
//   motor torque on the rotor, saturated at the stall torque; Coulomb + viscous friction
//   on the motor shaft; quadrature encoder on the motor shaft; force sensor at the tip.
// Objects: point masses on a line, pushed by the controller's virtual forces.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "sim/params.h"
#include "sim/random.h"

namespace dyadsim::sim {

inline constexpr int kMaxHandles = 4;  // HRP: two humans and their two hidden robots
inline constexpr int kMaxObjects = 2;  // HRP and ALONE: one object per subject

struct Layout {
  int handles = 2;  // [1, kMaxHandles]
  int objects = 1;  // [0, kMaxObjects]
};

// Inputs held for one control tick.
struct RigInput {
  std::array<double, kMaxHandles> motor_torque{};  // N·m at the motor shaft, commanded
  std::array<double, kMaxHandles> finger_force{};  // N at the handle tip, + = rightward
  std::array<double, kMaxObjects> object_force{};  // N on the virtual object, + = rightward
};

// What the firmware can read, sampled at the end of the tick.
struct HandleSensors {
  std::int64_t encoder_counts = 0;  // motor shaft, quadrature counts
  double force = 0.0;               // N, force sensor between finger and handle
};

// Ground truth, for logs, tests and analysis (controllers do not see it).
struct HandleTruth {
  double tip_position = 0.0;   // m, R_h θ_s
  double tip_velocity = 0.0;   // m/s
  double sector_angle = 0.0;   // rad, unwrapped
  double motor_angle = 0.0;    // rad, unwrapped
  double motor_velocity = 0.0; // rad/s
  double cable_stretch = 0.0;  // m, r_p θ_m + r_s θ_s (0 = cable at rest)
  double motor_torque = 0.0;   // N·m actually applied (after saturation)
  double finger_force = 0.0;   // N applied at the tip
};

struct ObjectTruth {
  double position = 0.0;  // m
  double velocity = 0.0;  // m/s
};

// Non-finite or runaway state. The step loop never throws: it records the first failure
// here and freezes; whoever runs the rig reports it and writes no data from it.
// A run is also unstable when its motors sit at their limit in more than
// rig.saturation_limit of the ticks: the rig counts only the torques it clips at the stall
// torque, the closed loop (controllers/closed_loop.h) adds its controller's force clamp
// and sets `saturated`.
struct Diagnostics {
  bool diverged = false;
  double time = 0.0;        // s, when it was detected
  std::string what;         // which body and quantity, or the saturation
  std::int64_t saturated_ticks = 0;  // ticks in which some motor torque was at its limit
  bool saturated = false;   // saturated_ticks > rig.saturation_limit × ticks (not set by the Rig)
  bool ok() const { return !diverged && !saturated; }
};

// Everything a snapshot needs to replay the rig bit for bit. The rig owns its generalized
// coordinates (one angle per turning body, one position per object) and writes the ODE
// bodies' rates from them every physics step; ODE's orientation does not enter the
// dynamics (rig.cpp). So these few numbers are the whole state.
struct RigState {
  struct Handle {
    double motor_angle = 0.0;      // rad, continuous (no wrapping)
    double sector_angle = 0.0;     // rad
    double motor_velocity = 0.0;   // rad/s
    double sector_velocity = 0.0;  // rad/s
    double force_filtered = 0.0;   // N, force-sensor low-pass state
    HandleSensors sensors;
    double applied_torque = 0.0;   // N·m, last tick's (for logs)
    double finger_force = 0.0;     // N, last tick's
  };
  struct Object {
    double position = 0.0;  // m
    double velocity = 0.0;  // m/s
  };
  std::int64_t tick = 0;
  std::array<Handle, kMaxHandles> handles{};
  std::array<Object, kMaxObjects> objects{};
  std::array<Stream::Position, kMaxHandles> noise{};
  Diagnostics diagnostics;
};

class Rig {
 public:
  // Validates params (throws std::invalid_argument) and builds the world at rest.
  // noise_key seeds the force-sensor noise; each handle draws from its own stream.
  Rig(const RigParams& params, Layout layout, StreamKey noise_key);
  ~Rig();
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  // Advances one control tick (params.substeps physics steps) with inputs held.
  // Returns false if the rig has diverged (now or before); the state is then frozen.
  bool step(const RigInput& input);

  const RigParams& params() const { return params_; }
  Layout layout() const { return layout_; }
  double time() const;                 // s, ticks × control_dt
  std::int64_t tick() const;
  const HandleSensors& sensors(int handle) const;
  HandleTruth handle(int handle) const;
  ObjectTruth object(int object) const;
  const Diagnostics& diagnostics() const;

  // Mechanical energy (J): kinetic energy of all bodies + cable strain energy.
  double energy() const;

  RigState state() const;
  void set_state(const RigState& s);

  // Puts handle `h` at tip position x (m) and velocity v (m/s) with the cable at rest,
  // and re-reads its encoder. For tests and probes that start away from the centre.
  void place_handle(int h, double x, double v);
  void place_object(int o, double x, double v);

 private:
  struct Impl;
  RigParams params_;
  Layout layout_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dyadsim::sim
