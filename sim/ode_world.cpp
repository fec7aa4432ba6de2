#include "sim/ode_world.h"

#include <mutex>

namespace dyadsim::sim {

namespace {

// Per-thread ODE data, released when the thread ends.
struct ThreadData {
  ThreadData() { dAllocateODEDataForThread(dAllocateMaskAll); }
  ~ThreadData() { dCleanupODEAllDataForThread(); }
};

// Sets a body's mass to `mass` with the same moment `inertia` about every axis through
// its centre of mass. Isotropic, so the world-frame inertia does not depend on the pose
// and the gyroscopic torque ω × Iω is zero: ODE is told not to compute it (measured: that
// computation was 15 % of a lean dWorldStep).
void set_mass(dBodyID body, double mass, double inertia) {
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(body, &m);
  dBodySetGyroscopicMode(body, 0);
}

// One angular-motor row about world z between body a and body b (b = null: the world),
// driving their relative rate to 0 with at most fmax (dInfinity: unbounded).
dJointID add_z_motor(dWorldID world, dBodyID a, dBodyID b, double fmax, double cfm) {
  const dJointID j = dJointCreateAMotor(world, nullptr);
  dJointAttach(j, a, b);
  dJointSetAMotorMode(j, dAMotorUser);
  dJointSetAMotorNumAxes(j, 1);
  dJointSetAMotorAxis(j, 0, 0, 0, 0, 1);  // rel 0: a fixed world axis, so no pose is read
  dJointSetAMotorParam(j, dParamVel, 0.0);
  dJointSetAMotorParam(j, dParamFMax, fmax);
  dJointSetAMotorParam(j, dParamCFM, cfm);
  return j;
}

}  // namespace

void OdeWorld::prepare_thread() {
  static std::once_flag init;
  std::call_once(init, [] { dInitODE2(0); });
  thread_local ThreadData data;
  (void)data;
}

OdeWorld::OdeWorld() {
  prepare_thread();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, 0);  // the handles turn in a plane; gravity is balanced
  dWorldSetAutoDisableFlag(world_, 0);
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
}

OdeWorld::~OdeWorld() {
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dThreadingFreeImplementation(threading_);
  dWorldDestroy(world_);
}

int handle_rows(const HandleParams& p) { return 1 + (p.coulomb_friction > 0 ? 1 : 0); }

namespace {

HandleBodies add_handle(dWorldID world, const HandleParams& p, double x, double physics_dt) {
  HandleBodies h;
  h.ratio = p.ratio();
  // Translational masses are the order of the real parts; no force or row moves them.
  h.sector = dBodyCreate(world);
  dBodySetPosition(h.sector, x, 0, 0);
  set_mass(h.sector, 0.03, p.sector_inertia);
  h.rotor = dBodyCreate(world);
  dBodySetPosition(h.rotor, x + 0.5, 0, 0);
  set_mass(h.rotor, 0.02, p.rotor_inertia * h.ratio * h.ratio);

  // The capstan cable: a spring-damper along the cable, through the row's softness, with
  // the position part supplied by the rig from its own angles (see rig.cpp). The row is
  // in sector-axis units, ω_s − ω_rotor = δ̇ / r_s, with a torque λ = r_s f: a cable
  // force f = −(h k + c) δ̇ needs CFM = 1 / ((h k + c) r_s²).
  const double rs = p.sector_radius;
  h.cable = add_z_motor(world, h.sector, h.rotor, dInfinity,
                        1.0 / ((physics_dt * p.cable_stiffness + p.cable_damping) * rs * rs));
  // Coulomb friction on the motor shaft, reflected: at most ratio × coulomb_friction about
  // the sector axis. Implicit, so it sticks and slips without chatter. ODE adds no row
  // for a motor with fmax = 0. Its softness is the world's CFM, as a hinge's motor row
  // had, reflected (÷ ratio²).
  h.friction = add_z_motor(world, h.rotor, nullptr, h.ratio * p.coulomb_friction,
                           dWorldGetCFM(world) / (h.ratio * h.ratio));
  return h;
}

ObjectBody add_object(dWorldID world, const ObjectParams& p, double y) {
  ObjectBody o;
  o.body = dBodyCreate(world);
  o.line_y = y;
  dBodySetPosition(o.body, 0, y, 0);
  const double r = 0.01;  // m; only the mass matters, nothing turns the object
  set_mass(o.body, p.mass, 0.4 * p.mass * r * r);
  return o;
}

void join_island(dWorldID world, dBodyID a, dBodyID b) {
  dJointAttach(dJointCreateNull(world, nullptr), a, b);
}

}  // namespace

WorldBodies add_rig_bodies(dWorldID world, const RigParams& p, int handles, int objects) {
  WorldBodies w;
  for (int i = 0; i < handles; ++i) w.handles.push_back(add_handle(world, p.handle, 1.0 * i, p.physics_dt()));
  for (int o = 0; o < objects; ++o) w.objects.push_back(add_object(world, p.object, 1.0 + o));
  // One island: every other body tied to the first handle's sector.
  const dBodyID hub = w.handles.empty() ? nullptr : w.handles[0].sector;
  for (int i = 1; i < handles; ++i) join_island(world, hub, w.handles[i].sector);
  if (hub != nullptr)
    for (const ObjectBody& o : w.objects) join_island(world, hub, o.body);
  return w;
}

}  // namespace dyadsim::sim
