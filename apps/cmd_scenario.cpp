// dyadsim scenario: print the fully resolved scenario (every key, defaults included).
#include <iostream>

#include "apps/commands.h"
#include "apps/scenario_options.h"

namespace dyadsim::apps {

void add_scenario_command(CLI::App& app) {
  auto o = std::make_shared<ScenarioOptions>();
  CLI::App* cmd = app.add_subcommand(
      "scenario", "Print the resolved scenario as YAML: defaults <- --scenario file <- --set, validated.\n"
                  "With no options it lists every key with its default.");
  o->add_to(*cmd);
  cmd->callback([o] { std::cout << scenarios::to_yaml(o->resolve()); });
}

}  // namespace dyadsim::apps
