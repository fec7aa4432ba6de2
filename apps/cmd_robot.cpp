// dyadsim robot: the robot partner's state machine and parameters.
//   dyadsim robot          the resolved parameters, one row per robot.* key (--scenario F,
//                          --seed, --set: as every scenario-driven command)
//   dyadsim robot --dot    the state machine as Graphviz, from the table the robot runs
//                          (e.g. dyadsim robot --dot | dot -Tsvg > robot.svg)
#include <iostream>
#include <sstream>
#include <string>

#include "agents/robot.h"
#include "apps/commands.h"
#include "apps/scenario_options.h"
#include "scenarios/scenario_doc.h"

namespace dyadsim::apps {

namespace {

// The robot.* rows of `dyadsim scenario --keys`: key, value, unit, range, source.
void print_params(const scenarios::Scenario& s, std::ostream& os) {
  std::istringstream lines(scenarios::keys_text(s));
  std::string line;
  for (bool header = true; std::getline(lines, line); header = false)
    if (header || line.starts_with("robot.")) os << line << '\n';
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
               "Example: dyadsim robot --scenario scenarios/paper.yaml --set robot.force_threshold=0.5");
  o->scenario.add_to(*cmd);
  cmd->add_flag("--dot", o->dot, "Print the state machine (Graphviz) generated from its transition table");
  cmd->callback([o] {
    if (o->dot) {
      std::cout << agents::robot_dot();
      return;
    }
    print_params(o->scenario.resolve(), std::cout);
  });
}

}  // namespace dyadsim::apps
