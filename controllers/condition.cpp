#include "controllers/condition.h"

namespace dyadsim::controllers {

std::string_view to_string(Role r) { return r == Role::kRobot ? "robot" : "human"; }

std::string_view to_string(Condition c) {
  switch (c) {
    case Condition::kHfop: return "HFOP";
    case Condition::kHrp: return "HRP";
    case Condition::kAlone: return "ALONE";
    case Condition::kRobotAlone: return "ROBOT_ALONE";
  }
  return "?";
}

std::optional<Condition> condition_from_string(std::string_view s) {
  for (Condition c : kAllConditions)
    if (to_string(c) == s) return c;
  return std::nullopt;
}

Topology topology(Condition c) {
  Topology t;
  t.condition = c;
  auto add_group = [&t](std::initializer_list<int> handles) {
    Group& g = t.groups[t.group_count];
    g.object = t.group_count;
    for (int h : handles) {
      g.handles[g.handle_count++] = h;
      t.group_of_handle[h] = t.group_count;
    }
    ++t.group_count;
  };
  switch (c) {
    case Condition::kHfop:
      t.humans = 2;
      add_group({0, 1});
      break;
    case Condition::kHrp:
      t.humans = 2;
      t.robots = 2;
      add_group({0, 2});
      add_group({1, 3});
      break;
    case Condition::kAlone:
      t.humans = 2;
      add_group({0});
      add_group({1});
      break;
    case Condition::kRobotAlone:
      t.robots = 1;
      add_group({0});
      break;
  }
  t.layout = {t.humans + t.robots, t.group_count};
  for (int h = 0; h < t.layout.handles; ++h) t.roles[h] = h < t.humans ? Role::kHuman : Role::kRobot;
  return t;
}

}  // namespace dyadsim::controllers
