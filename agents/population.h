// The population synthetic subjects are drawn from: for every trait of HumanTraits, a
// normal distribution (mean, SD) truncated to the trait's range. A protocol run is a
// sample of different people: each subject's traits are drawn once, from a stream keyed
// by (seed, replication, dyad, subject), and kept for all of that subject's trials.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "agents/human.h"
#include "sim/field.h"
#include "sim/random.h"

namespace dyadsim::agents {

struct TraitDistribution {
  double mean = 0.0;
  double sd = 0.0;  // >= 0; 0 gives every subject the mean
};

// One entry per trait: its name, its field in HumanTraits, its range. The single list
// that population sampling, validation and the scenario schema all read.
struct TraitInfo {
  std::string_view name;
  double HumanTraits::*field;
  double min, max;  // the trait's plausible range (units of the field)
  double default_sd;  // between-subject SD of the default population (units of the field)
};
inline constexpr int kTraitCount = 21;
const std::array<TraitInfo, kTraitCount>& trait_table();

struct PopulationParams {
  // Defaults: HumanTraits' defaults as means (`dyadsim calibrate`'s output for the
  // searched traits), and TraitInfo::default_sd: about 15 % of the pre-calibration means,
  // a between-subject spread of the order seen in the motor-control literature.
  std::array<TraitDistribution, kTraitCount> traits = default_traits();
  TraitDistribution& operator[](std::string_view name);
  const TraitDistribution& operator[](std::string_view name) const;
  static std::array<TraitDistribution, kTraitCount> default_traits();
  // Throws std::invalid_argument naming "humans.<trait>.mean|sd" and the bad value.
  void validate() const;
};

// Each trait's unit and the source of its range and default, in trait_table() order (a
// test checks the names agree). Apart from the table only because population.cpp belongs
// to the humans' model: fold it into TraitInfo when that file is next edited.
struct TraitNote {
  std::string_view name, unit, source;
};
inline constexpr std::string_view kCalibrated = "fitted by dyadsim calibrate (scenarios/calibration/)";
inline constexpr std::array<TraitNote, kTraitCount> kTraitNotes = {{
    {"visual_delay", "s", "literature: 80-150 ms"},
    {"haptic_delay", "s", "literature: ≈ 50 ms"},
    {"stiffness", "N/m", "ours: finger-hand impedance around the intent"},
    {"damping", "N·s/m", "ours: ζ ≈ 0.5 on the 54-68 g the hand moves"},
    {"force_limit", "N", "paper: efforts below 5 N"},
    {"activation_tau", "s", "literature: muscle activation ≈ 40 ms"},
    {"noise_fraction", "", "ours: motor noise SD as a fraction of |force|"},
    {"noise_floor", "N", "ours: motor noise SD at rest"},
    {"intent_noise", "m", "ours: the intent's slow wander, corrected by sight"},
    {"lead", "s", "ours: how far ahead on the path the hand aims"},
    {"feedback_gain", "1/s", "ours: correction of the seen tracking error"},
    {"start_mean", "s", kCalibrated},
    {"start_sd", "s", "ours"},
    {"movement_time", "s", kCalibrated},
    {"detect_fraction", "", kCalibrated},
    {"uninformed_wait", "s", kCalibrated},
    {"yield_force", "N", kCalibrated},
    {"yield_time", "s", kCalibrated},
    {"follow_time", "s", kCalibrated},
    {"force_acuity", "N", "literature: force JNDs 5-10 % of 0.5-1.5 N (Jones 1989; Pang, Tan & Durlach 1991)"},
    {"change_of_mind", "", "ours: off (0); the mechanism is Resulaj et al. 2009"},
}};

// Every trait as v("<trait>.mean", spec, mean) and v("<trait>.sd", spec, sd), in table order.
template <sim::params_of<PopulationParams> P, class V>
void visit_fields(P& p, V&& v) {
  for (int i = 0; i < kTraitCount; ++i) {
    const TraitInfo& t = trait_table()[i];
    const TraitNote& note = kTraitNotes[i];
    const std::string name(t.name);
    v(name + ".mean", sim::FieldSpec{note.unit, sim::Range::closed(t.min, t.max), note.source}, p.traits[i].mean);
    v(name + ".sd",
      sim::FieldSpec{note.unit, sim::Range::at_least(0.0),
                     t.default_sd > 0.0 ? "ours: ≈ 15 % of the pre-calibration mean" : "ours: 0, every subject alike"},
      p.traits[i].sd);
  }
}

HumanTraits draw_traits(const PopulationParams& p, sim::Stream& rng);

}  // namespace dyadsim::agents
