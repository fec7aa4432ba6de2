#include "sim/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dyadsim::sim {

namespace {

[[noreturn]] void reject(const std::string& field, double value, const std::string& expected) {
  std::ostringstream os;
  os << field << " = " << value << ": must be " << expected;
  throw std::invalid_argument(os.str());
}

void require_range(const std::string& field, double v, double lo, double hi,
                   bool lo_open, bool hi_open, const std::string& expected) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok) reject(field, v, expected);
}

void require_positive(const std::string& field, double v) {
  if (!(std::isfinite(v) && v > 0.0)) reject(field, v, "a finite number > 0");
}

void require_non_negative(const std::string& field, double v) {
  if (!(std::isfinite(v) && v >= 0.0)) reject(field, v, "a finite number >= 0");
}

}  // namespace

double HandleParams::effective_mass() const {
  const double n = ratio();
  return (sector_inertia + rotor_inertia * n * n) / (handle_radius * handle_radius);
}

void RigParams::validate() const {
  const std::string h = "rig.handle.";
  const HandleParams& p = handle;
  require_range(h + "handle_radius", p.handle_radius, 0.0, 0.5, true, false, "in (0, 0.5]");
  require_range(h + "sector_radius", p.sector_radius, 0.0, 0.5, true, false, "in (0, 0.5]");
  require_positive(h + "capstan_radius", p.capstan_radius);
  if (!(p.capstan_radius < p.sector_radius))
    reject(h + "capstan_radius", p.capstan_radius, "< rig.handle.sector_radius");
  require_positive(h + "rotor_inertia", p.rotor_inertia);
  require_positive(h + "sector_inertia", p.sector_inertia);
  require_positive(h + "stall_torque", p.stall_torque);
  require_range(h + "cable_stiffness", p.cable_stiffness, 1e2, 1e9, false, false, "in [1e2, 1e9]");
  require_non_negative(h + "cable_damping", p.cable_damping);
  require_non_negative(h + "coulomb_friction", p.coulomb_friction);
  require_non_negative(h + "viscous_friction", p.viscous_friction);
  if (p.encoder_counts_per_rev < 4) reject(h + "encoder_counts_per_rev", p.encoder_counts_per_rev, ">= 4");
  require_non_negative(h + "force_noise_sd", p.force_noise_sd);
  require_positive(h + "force_bandwidth_hz", p.force_bandwidth_hz);

  require_positive("rig.object.mass", object.mass);
  require_non_negative("rig.object.damping", object.damping);

  require_range("rig.control_dt", control_dt, 0.0, 0.01, true, false, "in (0, 0.01]");
  if (substeps < 1 || substeps > 1000) reject("rig.substeps", substeps, "an integer in [1, 1000]");
  require_positive("rig.divergence_speed", divergence_speed);
}

}  // namespace dyadsim::sim
