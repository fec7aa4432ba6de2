// The dyadsim subcommands. Each registers its options and a callback on the app; the
// work itself is done by the libraries.
#pragma once

#include <CLI/CLI.hpp>

namespace dyadsim::apps {

void add_probe_command(CLI::App& app);
void add_task_command(CLI::App& app);
void add_trial_command(CLI::App& app);
void add_scenario_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);
void add_robot_command(CLI::App& app);
void add_human_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_merge_command(CLI::App& app);
void add_regress_command(CLI::App& app);

}  // namespace dyadsim::apps
