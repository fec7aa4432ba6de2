// The one wall around ODE. Rig builds its bodies through these functions, and the
// benchmark builds the very same bodies to time a bare dWorldStep against a full tick.
// Nothing outside sim/ (and bench/) includes this header.
#pragma once

#include <ode/ode.h>

#include <vector>

#include "sim/params.h"

namespace dyadsim::sim {

// An ODE world that can be stepped from any thread. ODE needs a process-wide init, data
// allocated for each thread that steps, and (measured on libode 0.16.2) its own
// self-threaded implementation per world, or two worlds in two threads crash.
class OdeWorld {
 public:
  OdeWorld();
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  dWorldID id() const { return world_; }
  // Makes the calling thread able to step ODE worlds (idempotent per thread).
  static void prepare_thread();

 private:
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
};

// The bodies and rows of one handle. Only rotation about z is simulated and the rig owns
// the angles (rig.cpp), so no body is hinged: each turns freely, and the only rows are the
// two the physics needs, both angular motors about the world z axis (their Jacobians have
// no linear part, so no row pushes a body sideways and no pose enters the solve).
//
// The rotor is simulated as reflected through the cable to the sector's axis: it turns at
// ω_rotor = −ω_m / ratio with inertia J_r·ratio², so the cable's constraint r_p ω_m +
// r_s ω_s = δ̇ becomes r_s (ω_s − ω_rotor) = δ̇, a relative-rate row that ODE's angular
// motor expresses. Torques on it are reflected the same way (rig.cpp).
struct HandleBodies {
  dBodyID sector = nullptr;      // sector + handle, inertia J_s, at rate ω_s
  dBodyID rotor = nullptr;       // motor rotor + capstan reflected: inertia J_r ratio², rate −ω_m / ratio
  dJointID cable = nullptr;      // sector–rotor angular motor, one unbounded soft row (CFM below)
  dJointID friction = nullptr;   // rotor–world angular motor, one row bounded by Coulomb friction
  double ratio = 1.0;            // r_s / r_p, the reflection factor
};

// The virtual object: a free body moving along world x, with no rows (only x-forces act on
// it, so it never leaves its line and never turns).
struct ObjectBody {
  dBodyID body = nullptr;
  double line_y = 0.0;  // m, the world y of its line
};

// ODE rows per physics step of one handle (1 cable + 1 friction, or none for zero friction)
// and of one object (none).
int handle_rows(const HandleParams& p);
inline constexpr int kObjectRows = 0;

// Every body and row of a rig, at rest: handle i's bodies at x = i and x = i + 0.5 on
// y = 0, object o at x = 0 on the line y = 1 + o, so world x is the object's position.
// The cable rows' CFM is set for a physics step of p.physics_dt() (see rig.cpp for how
// the stiffness acts).
//
// All bodies are joined into one island by null joints, which add no rows: ODE then makes
// one pass per step instead of one per handle and per object. The solve is the same
// (its matrix is block diagonal); measured: bit-identical trajectories, 11 % fewer
// instructions per HFOP trial.
struct WorldBodies {
  std::vector<HandleBodies> handles;
  std::vector<ObjectBody> objects;
};
WorldBodies add_rig_bodies(dWorldID world, const RigParams& p, int handles, int objects);

}  // namespace dyadsim::sim
