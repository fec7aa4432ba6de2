#include "sim/rig.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/kinematics.h"
#include "sim/ode_world.h"

// Two design decisions, both forced by what ODE 0.16.2 does (measured here):
//
// 1. The rig owns the generalized coordinates. After every physics step it integrates
//    each body's angle from ODE's new angular velocity (θ += h ω, the same semi-implicit
//    Euler ODE uses). ODE's own rotation update is never read: dBodySetQuaternion
//    renormalizes, and renormalizing an already normalized quaternion changes its last
//    bits in ≈ 20 % of cases, so a snapshot of raw body state could not be restored bit
//    for bit; ODE's linearized quaternion update also under-rotates fast bodies (the
//    motor turns ≈ 15× faster than the handle), which would creep into the cable
//    stretch. So angles never wrap, nothing drifts, and (θ, ω) per body is the whole state.
//    Since the rig owns the angles, no hinge rows are needed (ode_world.h): the bodies
//    turn freely under two angular-motor rows about world z. ODE's orientation does not
//    even enter the dynamics: with z-only torques, rows about world z, isotropic inertia
//    and no gyroscopic term, a quaternion (q0, 0, 0, q3) keeps its x and y parts exactly
//    0, so the rotation's z row and column are exactly (0, 0, 1) and the world inverse
//    inertia's z entry is exactly 1/J at any angle. A restored snapshot therefore steps
//    bit for bit as the original did, whatever ODE's orientation.
//
// 2. How the cable acts. ODE's implicit spring makes a constraint row soft with
//      ERP = h k / (h k + c),  CFM = 1 / (h k + c),
//    i.e. cable force f = −k δ_{n+1} − c δ̇_{n+1} with δ_{n+1} = δ_n + h δ̇_{n+1}. The ERP
//    part needs δ_n, which ODE would have to accumulate from the rows' rates. We keep
//    ERP = 0 and apply −k δ_n ourselves as torques on rotor and sector, with
//    δ = r_p θ_m + r_s θ_s from our own angles. The cable row has J v = δ̇ / r_s, so the
//    solve gives f = −k δ_n − (h k + c) δ̇_{n+1}: the same discrete dynamics as ODE's
//    ERP/CFM spring, stable at any stiffness, with all of its state in RigState.

namespace dyadsim::sim {

namespace {

// Sets a handle body turning at `rate` about z.
void set_rate(dBodyID b, double rate) { dBodySetAngularVel(b, 0, 0, rate); }

}  // namespace

struct Rig::Impl {
  OdeWorld world;
  std::vector<HandleBodies> bodies;
  std::vector<ObjectBody> objects;
  RigState s;  // generalized coordinates, sensors, diagnostics: the whole state
  std::array<Stream, kMaxHandles> noise;
  double force_alpha = 0.0;  // force-sensor low-pass coefficient per control tick

  explicit Impl(const StreamKey& key) : noise{stream(key, 0), stream(key, 1), stream(key, 2), stream(key, 3)} {}

  static Stream stream(StreamKey key, std::uint32_t handle) {
    key.c = handle;
    key.purpose = StreamPurpose::kForceSensorNoise;
    return Stream(key);
  }

  // Writes every body's ODE velocity from the generalized coordinates. Positions never
  // change (no force or row moves a handle body; an object's is its own coordinate).
  void write_bodies(const Layout& layout) {
    for (int i = 0; i < layout.handles; ++i) write_handle(i);
    for (int o = 0; o < layout.objects; ++o) {
      dBodySetPosition(objects[o].body, s.objects[o].position, objects[o].line_y, 0);
      dBodySetLinearVel(objects[o].body, s.objects[o].velocity, 0, 0);
    }
  }
  void write_handle(int i) {
    set_rate(bodies[i].sector, s.handles[i].sector_velocity);
    set_rate(bodies[i].rotor, -s.handles[i].motor_velocity / bodies[i].ratio);
  }
};

Rig::Rig(const RigParams& params, Layout layout, StreamKey noise_key)
    : params_(params), layout_(layout) {
  params_.validate();
  if (layout.handles < 1 || layout.handles > kMaxHandles)
    throw std::invalid_argument("rig layout: handles = " + std::to_string(layout.handles) +
                                ": must be in [1, " + std::to_string(kMaxHandles) + "]");
  if (layout.objects < 0 || layout.objects > kMaxObjects)
    throw std::invalid_argument("rig layout: objects = " + std::to_string(layout.objects) +
                                ": must be in [0, " + std::to_string(kMaxObjects) + "]");
  impl_ = std::make_unique<Impl>(noise_key);
  // Bodies apart from each other (there is no collision detection anyway), in one island.
  WorldBodies w = add_rig_bodies(impl_->world.id(), params_, layout_.handles, layout_.objects);
  impl_->bodies = std::move(w.handles);
  impl_->objects = std::move(w.objects);
  impl_->force_alpha =
      1.0 - std::exp(-2.0 * std::numbers::pi * params_.handle.force_bandwidth_hz * params_.control_dt);
}

Rig::~Rig() = default;

bool Rig::step(const RigInput& in) {
  Impl& m = *impl_;
  RigState& st = m.s;
  if (st.diagnostics.diverged) return false;
  const HandleParams& p = params_.handle;
  const double h = params_.physics_dt();
  const double rp = p.capstan_radius, rs = p.sector_radius;

  auto fail = [&](const std::string& what) {
    st.diagnostics.diverged = true;
    st.diagnostics.time = time();
    st.diagnostics.what = what;
    return false;
  };

  // Inputs, held over the tick. Non-finite input would crash ODE: report it instead.
  bool clipped = false;
  for (int i = 0; i < layout_.handles; ++i) {
    const double cmd = in.motor_torque[i];
    if (!std::isfinite(cmd) || !std::isfinite(in.finger_force[i]))
      return fail("handle " + std::to_string(i) + ": non-finite input");
    st.handles[i].applied_torque = std::clamp(cmd, -p.stall_torque, p.stall_torque);
    clipped = clipped || st.handles[i].applied_torque != cmd;
    st.handles[i].finger_force = in.finger_force[i];
  }
  for (int o = 0; o < layout_.objects; ++o)
    if (!std::isfinite(in.object_force[o])) return fail("object " + std::to_string(o) + ": non-finite input");
  if (clipped) ++st.diagnostics.saturated_ticks;

  for (int sub = 0; sub < params_.substeps; ++sub) {
    for (int i = 0; i < layout_.handles; ++i) {
      const HandleBodies& b = m.bodies[i];
      const RigState::Handle& hs = st.handles[i];
      const double cable = -p.cable_stiffness * (rp * hs.motor_angle + rs * hs.sector_angle);  // N
      // The rotor is reflected to the sector's axis (ode_world.h): a motor-shaft torque τ
      // acts there as −ratio·τ.
      const double motor = hs.applied_torque + cable * rp - p.viscous_friction * hs.motor_velocity;
      dBodyAddTorque(b.rotor, 0, 0, -b.ratio * motor);
      // The finger pushes tangentially at the handle tip, R_h from the pivot: a torque
      // R_h F about the pivot (the pivot takes the force itself).
      dBodyAddTorque(b.sector, 0, 0, cable * rs + p.handle_radius * hs.finger_force);
    }
    for (int o = 0; o < layout_.objects; ++o)
      dBodyAddForce(m.objects[o].body, in.object_force[o] - params_.object.damping * st.objects[o].velocity, 0, 0);

    dWorldStep(m.world.id(), h);

    // Read the new velocities, integrate the angles, check, write the rates back.
    for (int i = 0; i < layout_.handles; ++i) {
      RigState::Handle& hs = st.handles[i];
      hs.motor_velocity = -m.bodies[i].ratio * dBodyGetAngularVel(m.bodies[i].rotor)[2];
      hs.sector_velocity = dBodyGetAngularVel(m.bodies[i].sector)[2];
      hs.motor_angle += h * hs.motor_velocity;
      hs.sector_angle += h * hs.sector_velocity;
      const double tip_speed = std::abs(hs.sector_velocity) * p.handle_radius;
      if (!std::isfinite(hs.motor_angle) || !std::isfinite(hs.sector_angle))
        return fail("handle " + std::to_string(i) + ": non-finite state");
      if (tip_speed > params_.divergence_speed) {
        std::ostringstream os;
        os << "handle " << i << ": tip speed " << tip_speed << " m/s > rig.divergence_speed";
        return fail(os.str());
      }
      m.write_handle(i);
    }
    for (int o = 0; o < layout_.objects; ++o) {
      RigState::Object& os = st.objects[o];
      os.position = dBodyGetPosition(m.objects[o].body)[0];
      os.velocity = dBodyGetLinearVel(m.objects[o].body)[0];
      if (!std::isfinite(os.position) || !std::isfinite(os.velocity))
        return fail("object " + std::to_string(o) + ": non-finite state");
      if (std::abs(os.velocity) > params_.divergence_speed) {
        std::ostringstream msg;
        msg << "object " << o << ": speed " << std::abs(os.velocity) << " m/s > rig.divergence_speed";
        return fail(msg.str());
      }
    }
  }
  ++st.tick;

  // Sensors, sampled at the end of the tick.
  const double step_angle = encoder_step_angle(p);
  for (int i = 0; i < layout_.handles; ++i) {
    RigState::Handle& hs = st.handles[i];
    hs.sensors.encoder_counts = static_cast<std::int64_t>(std::floor(hs.motor_angle / step_angle));
    hs.force_filtered += m.force_alpha * (hs.finger_force - hs.force_filtered);
    hs.sensors.force = hs.force_filtered + p.force_noise_sd * m.noise[i].normal();
  }
  return true;
}

double Rig::time() const { return static_cast<double>(impl_->s.tick) * params_.control_dt; }
std::int64_t Rig::tick() const { return impl_->s.tick; }
const HandleSensors& Rig::sensors(int i) const { return impl_->s.handles.at(i).sensors; }
const Diagnostics& Rig::diagnostics() const { return impl_->s.diagnostics; }

HandleTruth Rig::handle(int i) const {
  const HandleParams& p = params_.handle;
  const RigState::Handle& hs = impl_->s.handles.at(i);
  HandleTruth t;
  t.sector_angle = hs.sector_angle;
  t.motor_angle = hs.motor_angle;
  t.tip_position = p.handle_radius * hs.sector_angle;
  t.tip_velocity = p.handle_radius * hs.sector_velocity;
  t.motor_velocity = hs.motor_velocity;
  t.cable_stretch = p.capstan_radius * hs.motor_angle + p.sector_radius * hs.sector_angle;
  t.motor_torque = hs.applied_torque;
  t.finger_force = hs.finger_force;
  return t;
}

ObjectTruth Rig::object(int o) const {
  const RigState::Object& s = impl_->s.objects.at(o);
  return {s.position, s.velocity};
}

double Rig::energy() const {
  const HandleParams& p = params_.handle;
  double e = 0.0;
  for (int i = 0; i < layout_.handles; ++i) {
    const RigState::Handle& hs = impl_->s.handles[i];
    const double stretch = p.capstan_radius * hs.motor_angle + p.sector_radius * hs.sector_angle;
    e += 0.5 * p.rotor_inertia * hs.motor_velocity * hs.motor_velocity +
         0.5 * p.sector_inertia * hs.sector_velocity * hs.sector_velocity +
         0.5 * p.cable_stiffness * stretch * stretch;
  }
  for (int o = 0; o < layout_.objects; ++o) {
    const double v = impl_->s.objects[o].velocity;
    e += 0.5 * params_.object.mass * v * v;
  }
  return e;
}

RigState Rig::state() const {
  RigState s = impl_->s;
  for (int i = 0; i < layout_.handles; ++i) s.noise[i] = impl_->noise[i].position();
  return s;
}

void Rig::set_state(const RigState& s) {
  impl_->s = s;
  for (int i = 0; i < layout_.handles; ++i) impl_->noise[i].set_position(s.noise[i]);
  impl_->write_bodies(layout_);
}

void Rig::place_handle(int i, double x, double v) {
  const HandleParams& p = params_.handle;
  RigState::Handle& hs = impl_->s.handles.at(i);
  hs.sector_angle = x / p.handle_radius;
  hs.sector_velocity = v / p.handle_radius;
  hs.motor_angle = -p.ratio() * hs.sector_angle;
  hs.motor_velocity = -p.ratio() * hs.sector_velocity;
  hs.sensors.encoder_counts = static_cast<std::int64_t>(std::floor(hs.motor_angle / encoder_step_angle(p)));
  impl_->write_bodies(layout_);
}

void Rig::place_object(int o, double x, double v) {
  impl_->s.objects.at(o) = {x, v};
  impl_->write_bodies(layout_);
}

}  // namespace dyadsim::sim
