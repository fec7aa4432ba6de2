// The population's keys: each `humans.<trait>` reaches its own HumanTraits field, and its
// default mean is that field's default. The mapping is listed here by hand, on purpose,
// so that a key bound to another field fails.
#include "agents/population.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace dyadsim::agents {
namespace {

std::vector<std::pair<std::string, double HumanTraits::*>> by_hand() {
  return {{"visual_delay", &HumanTraits::visual_delay},     {"haptic_delay", &HumanTraits::haptic_delay},
          {"stiffness", &HumanTraits::stiffness},           {"damping", &HumanTraits::damping},
          {"force_limit", &HumanTraits::force_limit},       {"activation_tau", &HumanTraits::activation_tau},
          {"noise_fraction", &HumanTraits::noise_fraction}, {"noise_floor", &HumanTraits::noise_floor},
          {"intent_noise", &HumanTraits::intent_noise},     {"lead", &HumanTraits::lead},
          {"feedback_gain", &HumanTraits::feedback_gain},   {"start_mean", &HumanTraits::start_mean},
          {"start_sd", &HumanTraits::start_sd},             {"movement_time", &HumanTraits::movement_time},
          {"detect_fraction", &HumanTraits::detect_fraction}, {"uninformed_wait", &HumanTraits::uninformed_wait},
          {"yield_force", &HumanTraits::yield_force},       {"yield_time", &HumanTraits::yield_time},
          {"follow_time", &HumanTraits::follow_time},       {"force_acuity", &HumanTraits::force_acuity},
          {"change_of_mind", &HumanTraits::change_of_mind}};
}

TEST(Population, EveryKeyIsDrawnIntoItsOwnField) {
  ASSERT_EQ(by_hand().size(), static_cast<size_t>(kTraitCount));
  // Each trait at its own value, a different fraction of its range, with no spread: the
  // draw is the mean.
  PopulationParams p;
  int i = 0;
  for (const TraitInfo& t : trait_table()) {
    p[t.name] = {t.min + (t.max - t.min) * (0.2 + 0.03 * i), 0.0};
    ++i;
  }
  sim::Stream rng({.seed = 1, .purpose = sim::StreamPurpose::kTest});
  const HumanTraits h = draw_traits(p, rng);
  for (const auto& [name, field] : by_hand()) EXPECT_EQ(h.*field, p[name].mean) << name;
}

TEST(Population, DefaultMeansAreTheTraitsDefaults) {
  const PopulationParams p;
  const HumanTraits d;
  for (const auto& [name, field] : by_hand()) EXPECT_EQ(p[name].mean, d.*field) << name;
}

}  // namespace
}  // namespace dyadsim::agents
