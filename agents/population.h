// The population synthetic subjects are drawn from: for every trait of HumanTraits, a
// normal distribution (mean, SD) truncated to the trait's range. A protocol run is a
// sample of different people: each subject's traits are drawn once, from a stream keyed
// by (seed, replication, dyad, subject), and kept for all of that subject's trials.
#pragma once

#include <array>
#include <string_view>

#include "agents/human.h"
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
inline constexpr int kTraitCount = 20;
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

HumanTraits draw_traits(const PopulationParams& p, sim::Stream& rng);

}  // namespace dyadsim::agents
