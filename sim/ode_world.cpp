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
// its centre of mass. Only rotation about z survives the hinges; the other entries are
// kept of the same order so the constraint solve stays well conditioned.
void set_mass(dBodyID body, double mass, double inertia) {
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(body, &m);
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

HandleBodies add_handle(dWorldID world, const HandleParams& p, double pivot_x, double physics_dt) {
  HandleBodies h;
  const double rotor_x = pivot_x + p.sector_radius + p.capstan_radius;
  h.pivot_x = pivot_x;
  h.rotor_x = rotor_x;

  // Masses only load the hinges; they are the order of the real parts.
  h.sector = dBodyCreate(world);
  dBodySetPosition(h.sector, pivot_x, 0, 0);
  set_mass(h.sector, 0.03, p.sector_inertia);
  h.rotor = dBodyCreate(world);
  dBodySetPosition(h.rotor, rotor_x, 0, 0);
  set_mass(h.rotor, 0.02, p.rotor_inertia);

  h.sector_hinge = dJointCreateHinge(world, nullptr);
  dJointAttach(h.sector_hinge, h.sector, nullptr);
  dJointSetHingeAnchor(h.sector_hinge, pivot_x, 0, 0);
  dJointSetHingeAxis(h.sector_hinge, 0, 0, 1);

  h.rotor_hinge = dJointCreateHinge(world, nullptr);
  dJointAttach(h.rotor_hinge, h.rotor, nullptr);
  dJointSetHingeAnchor(h.rotor_hinge, rotor_x, 0, 0);
  dJointSetHingeAxis(h.rotor_hinge, 0, 0, 1);
  // Coulomb friction: a motor row driving the relative speed to zero with at most
  // coulomb_friction N·m. Implicit, so it sticks and slips without chatter.
  dJointSetHingeParam(h.rotor_hinge, dParamVel, 0.0);
  dJointSetHingeParam(h.rotor_hinge, dParamFMax, p.coulomb_friction);

  // The capstan cable. ParallelAxes: the wheels turn opposite ways. As built (libode
  // 0.16.2) the ratio is radius1 / radius2, the header says the reverse. The joint needs
  // two bodies and copies the world's ERP/CFM when created, so both are set here.
  h.cable = dJointCreateTransmission(world, nullptr);
  dJointAttach(h.cable, h.rotor, h.sector);
  dJointSetTransmissionMode(h.cable, dTransmissionParallelAxes);
  dJointSetTransmissionRatio(h.cable, p.capstan_radius / p.sector_radius);
  dJointSetTransmissionAnchor1(h.cable, rotor_x, 0, 0);
  dJointSetTransmissionAnchor2(h.cable, pivot_x, 0, 0);
  dJointSetTransmissionAxis(h.cable, 0, 0, 1);
  // Spring-damper through the constraint, with the position (ERP) part supplied by the
  // rig from its own unwrapped angles: ERP = 0, CFM = 1/(h k + c). See rig.cpp.
  dJointSetTransmissionParam(h.cable, dParamERP, 0.0);
  dJointSetTransmissionParam(h.cable, dParamCFM,
                             1.0 / (physics_dt * p.cable_stiffness + p.cable_damping));
  return h;
}

ObjectBody add_object(dWorldID world, const ObjectParams& p, double y) {
  ObjectBody o;
  o.body = dBodyCreate(world);
  dBodySetPosition(o.body, 0, y, 0);
  const double r = 0.01;  // m; only the mass matters, the slider locks rotation
  set_mass(o.body, p.mass, 0.4 * p.mass * r * r);
  o.slider = dJointCreateSlider(world, nullptr);
  dJointAttach(o.slider, o.body, nullptr);
  dJointSetSliderAxis(o.slider, 1, 0, 0);
  return o;
}

}  // namespace dyadsim::sim
