// dyadsim robot: the robot partner's state machine and parameters.
//   dyadsim robot          the resolved default parameters, one row per robot.* key
//   dyadsim robot --dot    the state machine as Graphviz, from the table the robot runs
//                          (e.g. dyadsim robot --dot | dot -Tsvg > robot.svg)
#include <charconv>
#include <cstdio>
#include <iostream>
#include <string>

#include "agents/robot.h"
#include "apps/commands.h"

namespace dyadsim::apps {

namespace {

std::string format_value(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}
std::string format_value(bool v) { return v ? "true" : "false"; }

void print_params(const agents::RobotParams& p, std::ostream& os) {
  char line[256];
  std::snprintf(line, sizeof line, "%-28s %-8s %s\n", "key", "value", "range; source");
  os << line;
  agents::visit_robot_params(p, [&](const char* name, const auto& value, const char* note) {
    const std::string key = std::string("robot.") + name;
    std::snprintf(line, sizeof line, "%-28s %-8s %s\n", key.c_str(), format_value(value).c_str(), note);
    os << line;
  });
}

}  // namespace

void add_robot_command(CLI::App& app) {
  auto dot = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "robot", "The robot partner (the paper's statistical state machine): print its default\n"
               "parameters as a table, or with --dot its state machine as Graphviz.");
  cmd->add_flag("--dot", *dot, "Print the state machine (Graphviz) generated from its transition table");
  cmd->callback([dot] {
    if (*dot) {
      std::cout << agents::robot_dot();
      return;
    }
    const agents::RobotParams p;
    p.validate();
    print_params(p, std::cout);
  });
}

}  // namespace dyadsim::apps
