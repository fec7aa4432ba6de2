// Tolerances shared by the test suite, in one place, each with its reason.
#pragma once

namespace dyadsim::test {

// Effective mass fitted from a force step vs the value from Params. Measured within
// 0.03 % in every condition (the fit of x = ½ a t² through the cable's ringing); the
// probe subtracts the friction it expects, and the viscous part alone is 0.9 % of the
// step at the probe's speed, so a rig that lost it must fail: 0.3 %, ten times the
// measured error and a third of that term.
inline constexpr double kEffectiveMassRelTol = 0.003;
// HFOP handles under 1 N opposing forces stay within this of each other.
inline constexpr double kHfopMismatch = 1e-3;  // m
// Energy drift of a frictionless, undamped rig turning coherently over 10 s, relative.
// dWorldStep's rows (the cable's angular motor) are velocity-level: drift comes from rounding only.
inline constexpr double kEnergyRelDrift = 1e-6;
// Cable stretch vs the static prediction F / k, relative (the rig is at rest: exact up to
// the settling of the Coulomb friction and rounding).
inline constexpr double kStaticRelTol = 1e-3;
// Bare handle (no coupling, no friction) accelerated by a tip force: the only departure
// from F = m a is the cable's compliance ringing, far below a percent.
inline constexpr double kBareMassRelTol = 0.01;
// Energy may rise by rounding only (relative per tick) in the passivity test.
inline constexpr double kEnergyRoundoff = 1e-12;
}  // namespace dyadsim::test
