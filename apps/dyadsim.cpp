// dyadsim: the command line. Each subcommand lives in its own file (apps/cmd_*.cpp),
// parses its options, calls the libraries and writes files.
#include <CLI/CLI.hpp>

#include <iostream>

#include "apps/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"dyadsim: haptic co-manipulation testbed (Roche & Saint-Bauzel)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dyadsim 0.1.0");
  dyadsim::apps::add_probe_command(app);
  dyadsim::apps::add_task_command(app);
  dyadsim::apps::add_trial_command(app);
  dyadsim::apps::add_scenario_command(app);
  dyadsim::apps::add_reproduce_command(app);
  dyadsim::apps::add_robot_command(app);
  dyadsim::apps::add_render_command(app);
  dyadsim::apps::add_calibrate_command(app);
  dyadsim::apps::add_batch_command(app);
  dyadsim::apps::add_sweep_command(app);
  dyadsim::apps::add_merge_command(app);
  dyadsim::apps::add_regress_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // usage errors, --help, and runs that report their own exit code
  } catch (const std::exception& e) {
    std::cerr << "dyadsim: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
