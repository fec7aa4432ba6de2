// The one wall around ODE. Rig builds its bodies through these functions, and the
// benchmark builds the very same bodies to time a bare dWorldStep against a full tick.
// Nothing outside sim/ (and bench/) includes this header.
#pragma once

#include <ode/ode.h>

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

// The bodies and joints of one handle.
struct HandleBodies {
  dBodyID rotor = nullptr;          // motor rotor + capstan, on rotor_hinge
  dBodyID sector = nullptr;         // sector + handle, on sector_hinge
  dJointID rotor_hinge = nullptr;   // to the world; its motor row models Coulomb friction
  dJointID sector_hinge = nullptr;  // to the world
  dJointID cable = nullptr;         // transmission joint, ParallelAxes, ratio r_p / r_s
  double pivot_x = 0.0;             // m, world x of the sector pivot
  double rotor_x = 0.0;             // m, world x of the motor axis
};

// The virtual object: a body on a slider along world x.
struct ObjectBody {
  dBodyID body = nullptr;
  dJointID slider = nullptr;
};

// Builds one handle with its sector pivot at (pivot_x, 0, 0), handle pointing down (−y)
// and at rest. The cable joint's CFM is set from the cable stiffness and damping for a
// physics step of physics_dt (see rig.cpp for how the stiffness acts).
HandleBodies add_handle(dWorldID world, const HandleParams& p, double pivot_x, double physics_dt);
// Objects sit at x = 0 on lines y = 1, 2, ... so world x is the object's position.
ObjectBody add_object(dWorldID world, const ObjectParams& p, double y);

}  // namespace dyadsim::sim
