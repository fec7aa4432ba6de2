#include "agents/population.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dyadsim::agents {

// Default SDs: 15 % of the pre-calibration means (written so, to stay bit-identical to
// the population the calibration searched with).
const std::array<TraitInfo, kTraitCount>& trait_table() {
  static const std::array<TraitInfo, kTraitCount> t = {{
      {"visual_delay", &HumanTraits::visual_delay, 0.05, 0.25, 0.15 * 0.11},
      {"haptic_delay", &HumanTraits::haptic_delay, 0.02, 0.12, 0.15 * 0.05},
      {"stiffness", &HumanTraits::stiffness, 50.0, 1000.0, 0.15 * 250.0},
      {"damping", &HumanTraits::damping, 0.5, 10.0, 0.15 * 4.0},
      {"force_limit", &HumanTraits::force_limit, 0.3, 5.0, 0.15 * 1.5},
      {"activation_tau", &HumanTraits::activation_tau, 0.01, 0.1, 0.15 * 0.04},
      {"noise_fraction", &HumanTraits::noise_fraction, 0.0, 0.5, 0.15 * 0.05},
      {"noise_floor", &HumanTraits::noise_floor, 0.0, 0.2, 0.15 * 0.02},
      {"intent_noise", &HumanTraits::intent_noise, 0.0, 0.01, 0.15 * 0.0015},
      {"lead", &HumanTraits::lead, 0.0, 0.5, 0.15 * 0.15},
      {"feedback_gain", &HumanTraits::feedback_gain, 0.0, 10.0, 0.15 * 2.0},
      {"start_mean", &HumanTraits::start_mean, 0.2, 1.5, 0.15 * 0.72},
      {"start_sd", &HumanTraits::start_sd, 0.01, 0.5, 0.15 * 0.12},
      {"movement_time", &HumanTraits::movement_time, 0.2, 1.5, 0.15 * 0.65},
      {"detect_fraction", &HumanTraits::detect_fraction, 0.05, 0.9, 0.15 * 0.3},
      {"uninformed_wait", &HumanTraits::uninformed_wait, 0.0, 1.5, 0.15 * 0.35},
      {"yield_force", &HumanTraits::yield_force, 0.1, 5.0, 0.15 * 1.0},
      {"yield_time", &HumanTraits::yield_time, 0.02, 1.0, 0.15 * 0.3},
      {"follow_time", &HumanTraits::follow_time, 0.1, 1.5, 0.15 * 0.25},
      {"force_acuity", &HumanTraits::force_acuity, 0.01, 0.5, 0.15 * 0.08},
      {"change_of_mind", &HumanTraits::change_of_mind, 0.0, 1.0, 0.0},
  }};
  return t;
}

std::array<TraitDistribution, kTraitCount> PopulationParams::default_traits() {
  const HumanTraits mean;
  std::array<TraitDistribution, kTraitCount> d{};
  for (int i = 0; i < kTraitCount; ++i) d[i] = {mean.*(trait_table()[i].field), trait_table()[i].default_sd};
  return d;
}

namespace {
int index_of(std::string_view name) {
  for (int i = 0; i < kTraitCount; ++i)
    if (trait_table()[i].name == name) return i;
  throw std::invalid_argument("humans: unknown trait '" + std::string(name) + "'");
}
}  // namespace

TraitDistribution& PopulationParams::operator[](std::string_view name) { return traits[index_of(name)]; }
const TraitDistribution& PopulationParams::operator[](std::string_view name) const { return traits[index_of(name)]; }

void PopulationParams::validate() const {
  for (int i = 0; i < kTraitCount; ++i) {
    const TraitInfo& t = trait_table()[i];
    const std::string key = "humans." + std::string(t.name);
    const TraitDistribution& d = traits[i];
    if (!(std::isfinite(d.mean) && d.mean >= t.min && d.mean <= t.max))
      throw std::invalid_argument(key + ".mean = " + std::to_string(d.mean) + ": must be in [" +
                                  std::to_string(t.min) + ", " + std::to_string(t.max) + "]");
    if (!(std::isfinite(d.sd) && d.sd >= 0.0))
      throw std::invalid_argument(key + ".sd = " + std::to_string(d.sd) + ": must be a finite number >= 0");
  }
}

HumanTraits draw_traits(const PopulationParams& p, sim::Stream& rng) {
  HumanTraits h;
  for (int i = 0; i < kTraitCount; ++i) {
    const TraitInfo& t = trait_table()[i];
    const TraitDistribution& d = p.traits[i];
    // Truncated normal by rejection (a fixed number of draws per trait keeps streams
    // aligned: always 8 draws, the first inside the range wins, else the mean).
    double v = d.mean;
    bool found = false;
    for (int k = 0; k < 8; ++k) {
      const double x = rng.normal(d.mean, d.sd);
      if (!found && x >= t.min && x <= t.max) v = x, found = true;
    }
    h.*(t.field) = v;
  }
  return h;
}

}  // namespace dyadsim::agents
