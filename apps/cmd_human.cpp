// dyadsim human: the synthetic subjects' traits and decision table.
//   dyadsim human          the default population, one row per humans.<trait> (mean, SD, range)
//   dyadsim human --dot    the decision table as Graphviz, from the table the humans run
//                          (e.g. dyadsim human --dot | dot -Tsvg > human.svg)
#include <cstdio>
#include <iostream>
#include <string>

#include "agents/population.h"
#include "apps/commands.h"

namespace dyadsim::apps {

void add_human_command(CLI::App& app) {
  auto dot = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "human", "The synthetic human subjects: print the default population's traits (mean, SD,\n"
               "range), or with --dot their decision table as Graphviz.");
  cmd->footer("Example: dyadsim human --dot | dot -Tpng -o humans.png");
  cmd->add_flag("--dot", *dot, "Print the decision table (Graphviz) generated from the transitions the humans run");
  cmd->callback([dot] {
    if (*dot) {
      std::cout << agents::human_dot();
      return;
    }
    const agents::PopulationParams p;
    char line[256];
    std::snprintf(line, sizeof line, "%-26s %-10s %-10s %s\n", "key", "mean", "sd", "range");
    std::cout << line;
    for (int i = 0; i < agents::kTraitCount; ++i) {
      const agents::TraitInfo& t = agents::trait_table()[i];
      const std::string key = "humans." + std::string(t.name);
      std::snprintf(line, sizeof line, "%-26s %-10.6g %-10.6g [%g, %g]\n", key.c_str(), p.traits[i].mean,
                    p.traits[i].sd, t.min, t.max);
      std::cout << line;
    }
  });
}

}  // namespace dyadsim::apps
