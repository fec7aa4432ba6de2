#include "sim/params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace dyadsim::sim {
namespace {

using testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct BadField {
  std::string field;                       // the name the message must contain
  std::function<void(RigParams&)> spoil;   // makes the params invalid
};

// Every field, spoiled at least once; the message names the field.
const std::vector<BadField>& bad_fields() {
  static const std::vector<BadField> v = {
      {"rig.handle.handle_radius", [](RigParams& p) { p.handle.handle_radius = 0.0; }},
      {"rig.handle.handle_radius", [](RigParams& p) { p.handle.handle_radius = kNaN; }},
      {"rig.handle.sector_radius", [](RigParams& p) { p.handle.sector_radius = -0.074; }},
      {"rig.handle.capstan_radius", [](RigParams& p) { p.handle.capstan_radius = 0.0; }},
      {"rig.handle.capstan_radius", [](RigParams& p) { p.handle.capstan_radius = 0.1; }},
      {"rig.handle.rotor_inertia", [](RigParams& p) { p.handle.rotor_inertia = -1e-7; }},
      {"rig.handle.sector_inertia", [](RigParams& p) { p.handle.sector_inertia = 0.0; }},
      {"rig.handle.stall_torque", [](RigParams& p) { p.handle.stall_torque = kNaN; }},
      {"rig.handle.cable_stiffness", [](RigParams& p) { p.handle.cable_stiffness = 1.0; }},
      {"rig.handle.cable_damping", [](RigParams& p) { p.handle.cable_damping = -2.0; }},
      {"rig.handle.coulomb_friction", [](RigParams& p) { p.handle.coulomb_friction = -1e-4; }},
      {"rig.handle.viscous_friction", [](RigParams& p) { p.handle.viscous_friction = kNaN; }},
      {"rig.handle.encoder_counts_per_rev", [](RigParams& p) { p.handle.encoder_counts_per_rev = 0; }},
      {"rig.handle.force_noise_sd", [](RigParams& p) { p.handle.force_noise_sd = -0.01; }},
      {"rig.handle.force_bandwidth_hz", [](RigParams& p) { p.handle.force_bandwidth_hz = 0.0; }},
      {"rig.object.mass", [](RigParams& p) { p.object.mass = -0.04; }},
      {"rig.object.mass", [](RigParams& p) { p.object.mass = 0.0; }},
      {"rig.object.damping", [](RigParams& p) { p.object.damping = kNaN; }},
      {"rig.control_dt", [](RigParams& p) { p.control_dt = 0.0; }},
      {"rig.control_dt", [](RigParams& p) { p.control_dt = -0.001; }},
      {"rig.substeps", [](RigParams& p) { p.substeps = 0; }},
      {"rig.divergence_speed", [](RigParams& p) { p.divergence_speed = 0.0; }},
  };
  return v;
}

TEST(RigParams, DefaultsAreValid) { EXPECT_NO_THROW(RigParams{}.validate()); }

TEST(RigParams, EveryInvalidFieldIsRejectedByName) {
  for (const BadField& b : bad_fields()) {
    RigParams p;
    b.spoil(p);
    try {
      p.validate();
      ADD_FAILURE() << b.field << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(b.field + " = ")) << e.what();
    }
  }
}

// Finite extremes that once passed validation and made ODE abort (rc 134, "ODE INTERNAL
// ERROR 1: assertion !bSafeNormalize4Fault") or ask for terabytes: each is refused with
// its key and value.
TEST(RigParams, FiniteExtremesAreRejectedWithKeyAndValue) {
  const std::vector<std::pair<std::string, std::function<void(RigParams&)>>> cases = {
      {"rig.object.mass = 1e+308", [](RigParams& p) { p.object.mass = 1e308; }},
      {"rig.handle.sector_inertia = 1e+308", [](RigParams& p) { p.handle.sector_inertia = 1e308; }},
      {"rig.handle.rotor_inertia = 1e+308", [](RigParams& p) { p.handle.rotor_inertia = 1e308; }},
      {"rig.handle.rotor_inertia = 1e-300", [](RigParams& p) { p.handle.rotor_inertia = 1e-300; }},
      {"rig.handle.handle_radius = 1e-300", [](RigParams& p) { p.handle.handle_radius = 1e-300; }},
      {"rig.handle.capstan_radius = 1e-300", [](RigParams& p) { p.handle.capstan_radius = 1e-300; }},
      {"rig.handle.stall_torque = 1e+308", [](RigParams& p) { p.handle.stall_torque = 1e308; }},
      {"rig.handle.cable_damping = 1e+308", [](RigParams& p) { p.handle.cable_damping = 1e308; }},
      {"rig.handle.coulomb_friction = 1e+308", [](RigParams& p) { p.handle.coulomb_friction = 1e308; }},
      {"rig.handle.viscous_friction = 1", [](RigParams& p) { p.handle.viscous_friction = 1.0; }},
      {"rig.handle.encoder_counts_per_rev = 1073741824", [](RigParams& p) { p.handle.encoder_counts_per_rev = 1 << 30; }},
      {"rig.handle.force_bandwidth_hz = 1e+308", [](RigParams& p) { p.handle.force_bandwidth_hz = 1e308; }},
      {"rig.object.damping = 1000", [](RigParams& p) { p.object.damping = 1000.0; }},
      {"rig.control_dt = 1e-12", [](RigParams& p) { p.control_dt = 1e-12; }},
      {"rig.divergence_speed = 1e+308", [](RigParams& p) { p.divergence_speed = 1e308; }},
      {"rig.saturation_limit = 1.5", [](RigParams& p) { p.saturation_limit = 1.5; }},
      {"rig.saturation_limit = -0.1", [](RigParams& p) { p.saturation_limit = -0.1; }},
  };
  for (const auto& [expected, spoil] : cases) {
    RigParams p;
    spoil(p);
    try {
      p.validate();
      ADD_FAILURE() << expected << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(expected + ": must be")) << e.what();
    }
  }
}

TEST(RigParams, RangeEndsAreAccepted) {
  RigParams p;
  p.object.mass = 100.0;
  p.handle.rotor_inertia = 1e-3;
  p.handle.sector_inertia = 1.0;
  p.control_dt = 1e-5;
  p.saturation_limit = 1.0;
  EXPECT_NO_THROW(p.validate());
}

TEST(HandleParams, DerivedQuantitiesFollowTheGeometry) {
  const HandleParams p;
  EXPECT_DOUBLE_EQ(p.ratio(), 0.074 / 0.005);
  const double n = p.ratio();
  EXPECT_DOUBLE_EQ(p.effective_mass(),
                   (p.sector_inertia + p.rotor_inertia * n * n) / (p.handle_radius * p.handle_radius));
}

}  // namespace
}  // namespace dyadsim::sim
