// dyadsim robot: the robot partner's state machine and parameters.
//   dyadsim robot          the resolved parameters, one row per robot.* key (--scenario F,
//                          --seed, --set: as every scenario-driven command)
//   dyadsim robot --dot    the state machine as Graphviz, from the table the robot runs
//                          (e.g. dyadsim robot --dot | dot -Tsvg > robot.svg)
#include <charconv>
#include <cstdio>
#include <iostream>
#include <string>

#include "agents/robot.h"
#include "apps/commands.h"
#include "apps/scenario_options.h"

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
  struct Options {
    ScenarioOptions scenario;
    bool dot = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "robot", "The robot partner (the paper's statistical state machine): print its parameters\n"
               "as the scenario resolves them, or with --dot its state machine as Graphviz.\n"
               "Example: dyadsim robot --scenario scenarios/paper.yaml --set robot.force_threshold_N=0.5");
  o->scenario.add_to(*cmd);
  cmd->add_flag("--dot", o->dot, "Print the state machine (Graphviz) generated from its transition table");
  cmd->callback([o] {
    if (o->dot) {
      std::cout << agents::robot_dot();
      return;
    }
    print_params(o->scenario.resolve().robot, std::cout);
  });
}

}  // namespace dyadsim::apps
