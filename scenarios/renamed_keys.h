// Scenario keys that have been renamed: the one table of them. An old key wherever a key is
// accepted (a scenario file, --set, a sweep's --grid, a calibration's parameters, the Python
// module's get and set) is an error naming its new name, e.g.
//   "--set robot.force_threshold_N=0.5: robot.force_threshold_N: renamed to robot.force_threshold".
// docs/scenario.md lists the table (`dyadsim scenario --markdown`).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace dyadsim::scenarios {

struct RenamedKey {
  std::string_view old_key;
  std::string_view new_key;
};

// Issue 14: the robot's keys in the humans' vocabulary (agents/human.h, HumanTraits), SI
// without a unit suffix (README, "Units").
inline constexpr std::array<RenamedKey, 10> kRenamedKeys = {{
    {"robot.force_threshold_N", "robot.force_threshold"},
    {"robot.hold_time_s", "robot.hold_time"},
    {"robot.start_time_mean_s", "robot.start_mean"},
    {"robot.start_time_sd_s", "robot.start_sd"},
    {"robot.one_extra_delay_s", "robot.uninformed_wait"},
    {"robot.movement_time_s", "robot.movement_time"},
    {"robot.body_stiffness_N_m", "robot.body_stiffness"},
    {"robot.choice_stiffness_N_m", "robot.choice_stiffness"},
    {"robot.damping_N_s_m", "robot.damping"},
    {"robot.lead_s", "robot.lead"},
}};

// The new name of `key` if it is an old one.
constexpr std::optional<std::string_view> renamed_to(std::string_view key) {
  for (const RenamedKey& r : kRenamedKeys)
    if (r.old_key == key) return r.new_key;
  return std::nullopt;
}

// What an error says after the old key: "renamed to <new key>".
inline std::string renamed_text(std::string_view new_key) { return "renamed to " + std::string(new_key); }

}  // namespace dyadsim::scenarios
