// dyadsim scenario: print the fully resolved scenario (every key, defaults included), or
// its schema: one line per key (--keys) or docs/scenario.md (--markdown).
#include <iostream>

#include "apps/commands.h"
#include "apps/scenario_options.h"
#include "scenarios/scenario_doc.h"

namespace dyadsim::apps {

void add_scenario_command(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    bool keys = false, markdown = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "scenario", "Print the resolved scenario as YAML: defaults <- --scenario file <- --set, validated.\n"
                  "With no options it lists every key with its default. --keys prints one line per key:\n"
                  "key, resolved value, unit, range, source; --markdown prints docs/scenario.md.\n"
                  "Example: dyadsim scenario --scenario scenarios/paper.yaml --keys");
  o->scenario.add_to(*cmd);
  auto* keys = cmd->add_flag("--keys", o->keys, "One line per key: key, resolved value, unit, range and source");
  cmd->add_flag("--markdown", o->markdown, "The keys as docs/scenario.md (generated; the resolved values as defaults)")
      ->excludes(keys);
  cmd->callback([o] {
    const scenarios::Scenario s = o->scenario.resolve();
    if (o->keys) std::cout << scenarios::keys_text(s);
    else if (o->markdown) std::cout << scenarios::markdown(s);
    else std::cout << scenarios::to_yaml(s);
  });
}

}  // namespace dyadsim::apps
