// Physical parameters of the rig: two (or four) HapKit-style 1-DOF handles and the
// virtual objects they share. Params are immutable once validated; the Rig holds state.
//
// Units are SI throughout. Each struct's visit_fields, below it, declares every field's
// key, unit, range and source once; the comments say why.
// "HapKit" means the public HapKit 3 design (Morimoto, Blikstein & Okamura 2014), which
// the paper's handles are modelled on.
#pragma once

#include <string>

#include "sim/field.h"

namespace dyadsim::sim {

// One handle: DC motor with a capstan, a cable, and a sector carrying the handle.
//
//   finger ──► handle tip ── R_h ── sector pivot ── r_s ═ cable ═ r_p ── motor rotor
//
// The sector turns opposite to the motor; the transmission ratio is r_s / r_p.
struct HandleParams {
  // The ranges below keep every body within what a desktop handle can be and what ODE's
  // solver integrates in double precision: extreme but finite values (1e308 kg·m²) make
  // ODE abort inside its quaternion update, so they are refused before a rig is built.
  // Radii: a handle a hand can hold, a sector that fits on a desk; a capstan of at least
  // 0.5 mm can carry a cable (ratio <= 1000).
  double handle_radius = 0.09;     // HapKit handle length
  double sector_radius = 0.074;    // HapKit sector
  double capstan_radius = 0.005;   // HapKit capstan
  // Rotor + capstan inertia about the motor axis. Chosen: a 370-size brushed DC motor
  // rotor (1-2 g·cm² in datasheets of that size) with a 10 mm capstan. Reflected to the
  // handle tip: J_r (r_s/r_p)² / R_h² ≈ 4 g.
  // Range: a 6 mm coreless micro-motor (≈ 1e-9) to a 10 kg·cm² servo motor (1e-3).
  double rotor_inertia = 1.5e-7;
  // Sector + handle inertia about the sector pivot. Chosen: a 25 g printed sector as a
  // half-disc of radius r_s (½ m r_s² ≈ 6.8e-5) plus a 5 g rod of length R_h pivoted at one
  // end (⅓ m R_h² ≈ 1.4e-5). Reflected to the tip ≈ 10 g.
  // Range: a 1 g sector of 1 cm (1e-7) to a 20 kg sector of 0.3 m (1 kg·m²).
  double sector_inertia = 8.0e-5;
  // Range: up to 10 N·m, beyond any desktop haptic motor.
  double stall_torque = 0.0167;    // HapKit motor; ≈ 2.7 N at the handle tip
  // Capstan cable, along the cable. Chosen: a 0.4 mm braided line, EA ≈ 10 kN over a
  // ≈ 0.1 m free length gives ≈ 1e5 N/m; cable mode ≈ 770 Hz at the default inertias.
  double cable_stiffness = 1.0e5;
  // Range: up to 1e4 N·s/m, far above critical for any cable here (≈ 40 at the
  // defaults); the bound keeps the joint's CFM = 1/(h k + c) an ordinary number.
  double cable_damping = 2.0;      // Chosen: ≈ 5 % of critical for that mode
  // Motor-shaft friction (brushes and bearings). Chosen: low-friction capstan drive;
  // 1e-4 N·m is ≈ 0.016 N at the tip, 1e-7 N·m·s/rad ≈ 0.003 N·s/m at the tip.
  // Ranges: Coulomb friction up to the largest stall torque; viscous friction is an
  // explicit torque −b ω, which decays monotonically over a physics step h only while
  // b h / rotor_inertia <= 1 (checked against the step).
  double coulomb_friction = 1.0e-4;  // at the motor shaft
  double viscous_friction = 1.0e-7;  // at the motor shaft
  // Quadrature encoder on the motor shaft. Chosen: 500 lines × 4 = 2000 counts/rev, i.e.
  // ≈ 19 µm at the handle tip.
  int encoder_counts_per_rev = 2000;  // up to 2^24: the finest optical encoders
  // Force sensor between finger and handle (strain gauge). Chosen: 0.01 N white noise and
  // a 200 Hz first-order bandwidth, typical of small load cells with an amplifier.
  // Ranges: noise up to 10 N, above the motor's whole force; bandwidth 0.1 Hz to 1 MHz.
  double force_noise_sd = 0.01;
  double force_bandwidth_hz = 200.0;

  // Transmission ratio r_s / r_p (sector turns 1 rad per ratio rad of the motor).
  double ratio() const { return sector_radius / capstan_radius; }
  // Mass felt at the handle tip if the cable were rigid: (J_s + J_r ratio²) / R_h².
  double effective_mass() const;
};

template <params_of<HandleParams> P, class V>
void visit_fields(P& p, V&& v) {
  constexpr std::string_view kHapKit = "HapKit 3 (Morimoto, Blikstein & Okamura 2014)";
  v("handle_radius", {"m", Range::closed(0.01, 0.5), kHapKit}, p.handle_radius);
  v("sector_radius", {"m", Range::closed(0.001, 0.5), kHapKit}, p.sector_radius);
  v("capstan_radius", {"m", Range::closed(0.0005, 0.5), kHapKit, "< rig.handle.sector_radius"}, p.capstan_radius);
  v("rotor_inertia", {"kg·m²", Range::closed(1e-9, 1e-3), "ours: a 370-size DC motor rotor with a 10 mm capstan"},
    p.rotor_inertia);
  v("sector_inertia", {"kg·m²", Range::closed(1e-7, 1.0), "ours: a 25 g printed sector and a 5 g rod"},
    p.sector_inertia);
  v("stall_torque", {"N·m", Range::left_open(0.0, 10.0), kHapKit}, p.stall_torque);
  v("cable_stiffness", {"N/m", Range::closed(1e2, 1e9), "ours: a 0.4 mm braided line, EA ≈ 10 kN over 0.1 m"},
    p.cable_stiffness);
  v("cable_damping", {"N·s/m", Range::closed(0.0, 1e4), "ours: ≈ 5 % of critical for the cable mode"},
    p.cable_damping);
  v("coulomb_friction", {"N·m", Range::closed(0.0, 10.0), "ours: a low-friction capstan drive"}, p.coulomb_friction);
  v("viscous_friction", {"N·m·s/rad", Range::at_least(0.0), "ours: a low-friction capstan drive",
                         "<= rig.handle.rotor_inertia / physics step"},
    p.viscous_friction);
  v("encoder_counts_per_rev", {"counts/rev", Range::closed(4, 1 << 24), "ours: 500 lines × 4"},
    p.encoder_counts_per_rev);
  v("force_noise_sd", {"N", Range::closed(0.0, 10.0), "ours: a small load cell with an amplifier"}, p.force_noise_sd);
  v("force_bandwidth_hz", {"Hz", Range::closed(0.1, 1e6), "ours: a small load cell with an amplifier"},
    p.force_bandwidth_hz);
}

// The shared virtual object: a 1-DOF point mass, simulated as a free ODE body pushed along x.
struct ObjectParams {
  // Range: 0.1 g to 100 kg (no 2.7 N handle moves more).
  double mass = 0.040;
  // An explicit force −c v: decays monotonically over a tick only while c dt / mass <= 1.
  double damping = 0.0;   // Paper: none
};

template <params_of<ObjectParams> P, class V>
void visit_fields(P& p, V&& v) {
  v("mass", {"kg", Range::closed(1e-4, 100.0), "paper: \"40 grams\", the weight of a surgical tool"}, p.mass);
  v("damping", {"N·s/m", Range::at_least(0.0), "paper: none", "<= rig.object.mass / rig.control_dt"}, p.damping);
}

struct RigParams {
  HandleParams handle;  // every handle of the rig is built from this
  ObjectParams object;
  // Range: 100 kHz to 100 Hz; a trial's tick count is checked against the scenario's
  // limits (scenarios/scenario.h), so a tiny step cannot ask for terabytes.
  double control_dt = 0.001;
  int substeps = 1;           // physics steps per control tick
  // A handle tip faster than this is reported as diverged (a person moves < 2 m/s). Up to
  // 1 km/s: a runaway must be caught before ODE's rotation update overflows.
  double divergence_speed = 50.0;
  // A trial whose motor torque sits at its limit (the coupling's force clamp or the
  // stall torque) in more than this fraction of the ticks is reported as unstable, like a
  // divergence: the controller no longer controls. Measured: the model agents never sit
  // there (0 ticks in every HFOP, HRP, ALONE and ROBOT_ALONE trial of the default scenario,
  // seeds 1-5, and of scenarios/smoke.yaml). The scripted agents, which never yield in a
  // conflict, hold HFOP and HRP at the limit in 25.5 % of the ticks (default scenario),
  // 27.2 % (smoke) and 45.4 % (every choice OPPO). A PID gone unstable
  // (coupling.pid.kd = 1e6) does in 99.996 %. Chosen: 0.9, twice the worst normal case.
  double saturation_limit = 0.9;  // a fraction of the ticks

  double physics_dt() const { return control_dt / substeps; }
  // Every declared range (visit_fields), then the rules across fields. Throws ParamError,
  // e.g. {rig.handle.sector_radius, -0.1, in [0.001, 0.5] m}.
  void validate() const;
};

template <params_of<RigParams> P, class V>
void visit_fields(P& p, V&& v) {
  visit_fields(p.handle, Prefixed{"handle.", v});
  visit_fields(p.object, Prefixed{"object.", v});
  v("control_dt", {"s", Range::closed(1e-5, 0.01), "paper: Xenomai real-time loop at 1 kHz",
                   "<= task.trial_duration / 3.6e6 (an hour at 1 kHz)"},
    p.control_dt);
  v("substeps", {"", Range::closed(1, 1000), "ours: one physics step per tick is stable at 1 kHz"}, p.substeps);
  v("divergence_speed", {"m/s", Range::left_open(0.0, 1000.0), "ours: a person moves < 2 m/s"}, p.divergence_speed);
  v("saturation_limit", {"", Range::closed(0.0, 1.0), "ours: twice the worst normal case (measured)"},
    p.saturation_limit);
}

}  // namespace dyadsim::sim
