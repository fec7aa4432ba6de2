// The paper's experimental conditions, and which handle is coupled to which object.
//
//   HFOP         human A ─┐                 one object, both see the same cursor
//                human B ─┴─ object 0
//   HRP          human A ── object 0 ── robot A     two hidden human-robot dyads
//                human B ── object 1 ── robot B
//   ALONE        human A ── object 0                each subject alone
//                human B ── object 1
//   ROBOT_ALONE  robot ── object 0                  the robot partner alone
//
// Handles are numbered humans first, then robots; robot k is the partner of human k.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "sim/rig.h"

namespace dyadsim::controllers {

enum class Condition { kHfop, kHrp, kAlone, kRobotAlone };
inline constexpr std::array<Condition, 4> kAllConditions = {
    Condition::kHfop, Condition::kHrp, Condition::kAlone, Condition::kRobotAlone};

std::string_view to_string(Condition c);  // "HFOP", "HRP", "ALONE", "ROBOT_ALONE"
std::optional<Condition> condition_from_string(std::string_view s);

enum class Role { kHuman, kRobot };
std::string_view to_string(Role r);  // "human", "robot"

// A virtual object and the handles tied to it.
struct Group {
  int object = 0;
  int handle_count = 0;               // 1 or 2
  std::array<int, 2> handles{-1, -1}; // handle indices
};

struct Topology {
  Condition condition = Condition::kHfop;
  sim::Layout layout;
  int group_count = 0;
  std::array<Group, sim::kMaxObjects> groups{};
  std::array<Role, sim::kMaxHandles> roles{};
  std::array<int, sim::kMaxHandles> group_of_handle{};  // which group each handle is in
  int humans = 0;
  int robots = 0;
};

Topology topology(Condition c);

}  // namespace dyadsim::controllers
