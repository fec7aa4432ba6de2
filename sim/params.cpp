#include "sim/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dyadsim::sim {

namespace {

template <class T>
[[noreturn]] void reject(const std::string& field, T value, const std::string& expected) {
  std::ostringstream os;
  os << field << " = " << value << ": must be " << expected;
  throw std::invalid_argument(os.str());
}

// A closed or half-open interval and its text, "[1e-09, 0.001]" or "(0, 10]".
struct Interval {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {  // NaN and infinities fail
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    std::ostringstream os;
    os << (lo_open ? '(' : '[') << lo << ", " << hi << (hi_open ? ')' : ']');
    return os.str();
  }
};

void require(const std::string& field, double v, const Interval& range, const std::string& unit) {
  if (!range.contains(v)) reject(field, v, "in " + range.text() + (unit.empty() ? "" : " " + unit));
}

}  // namespace

double HandleParams::effective_mass() const {
  const double n = ratio();
  return (sector_inertia + rotor_inertia * n * n) / (handle_radius * handle_radius);
}

// The ranges and their reasons are stated beside each field in params.h.
void RigParams::validate() const {
  const std::string h = "rig.handle.";
  const HandleParams& p = handle;
  require(h + "handle_radius", p.handle_radius, {0.01, 0.5}, "m");
  require(h + "sector_radius", p.sector_radius, {0.001, 0.5}, "m");
  require(h + "capstan_radius", p.capstan_radius, {0.0005, 0.5}, "m");
  if (!(p.capstan_radius < p.sector_radius))
    reject(h + "capstan_radius", p.capstan_radius, "< rig.handle.sector_radius");
  require(h + "rotor_inertia", p.rotor_inertia, {1e-9, 1e-3}, "kg·m²");
  require(h + "sector_inertia", p.sector_inertia, {1e-7, 1.0}, "kg·m²");
  require(h + "stall_torque", p.stall_torque, {0.0, 10.0, true}, "N·m");
  require(h + "cable_stiffness", p.cable_stiffness, {1e2, 1e9}, "N/m");
  require(h + "cable_damping", p.cable_damping, {0.0, 1e4}, "N·s/m");
  require(h + "coulomb_friction", p.coulomb_friction, {0.0, 10.0}, "N·m");
  if (p.encoder_counts_per_rev < 4 || p.encoder_counts_per_rev > (1 << 24))
    reject(h + "encoder_counts_per_rev", p.encoder_counts_per_rev, "an integer in [4, 16777216]");
  require(h + "force_noise_sd", p.force_noise_sd, {0.0, 10.0}, "N");
  require(h + "force_bandwidth_hz", p.force_bandwidth_hz, {0.1, 1e6}, "Hz");

  require("rig.object.mass", object.mass, {1e-4, 100.0}, "kg");

  require("rig.control_dt", control_dt, {1e-5, 0.01}, "s");
  if (substeps < 1 || substeps > 1000) reject("rig.substeps", substeps, "an integer in [1, 1000]");
  require("rig.divergence_speed", divergence_speed, {0.0, 1000.0, true}, "m/s");
  require("rig.saturation_limit", saturation_limit, {0.0, 1.0}, "(a fraction of the ticks)");

  // Explicit damping (−b ω on the rotor, −c v on the object) decays monotonically over one
  // step only while b h / J <= 1: checked once the step and the inertias are known good.
  require(h + "viscous_friction", p.viscous_friction, {0.0, p.rotor_inertia / physics_dt()},
          "N·m·s/rad (up to rig.handle.rotor_inertia / physics step)");
  require("rig.object.damping", object.damping, {0.0, object.mass / control_dt},
          "N·s/m (up to rig.object.mass / rig.control_dt)");
}

}  // namespace dyadsim::sim
