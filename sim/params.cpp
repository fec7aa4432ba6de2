#include "sim/params.h"


namespace dyadsim::sim {

double HandleParams::effective_mass() const {
  const double n = ratio();
  return (sector_inertia + rotor_inertia * n * n) / (handle_radius * handle_radius);
}

// The ranges are declared once, in params.h's visit_fields; here the rules across fields.
void RigParams::validate() const {
  check_fields(*this, "rig.");
  const HandleParams& p = handle;
  if (!(p.capstan_radius < p.sector_radius))
    reject("rig.handle.capstan_radius", p.capstan_radius, "< rig.handle.sector_radius = " + format_number(p.sector_radius));
  // Explicit damping (−b ω on the rotor, −c v on the object) decays monotonically over one
  // step only while b h / J <= 1: checked once the step and the inertias are known good.
  if (!(p.viscous_friction <= p.rotor_inertia / physics_dt()))
    reject("rig.handle.viscous_friction", p.viscous_friction,
           "<= rig.handle.rotor_inertia / physics step = " + format_number(p.rotor_inertia / physics_dt()) +
               " N·m·s/rad");
  if (!(object.damping <= object.mass / control_dt))
    reject("rig.object.damping", object.damping,
           "<= rig.object.mass / rig.control_dt = " + format_number(object.mass / control_dt) + " N·s/m");
}

}  // namespace dyadsim::sim
