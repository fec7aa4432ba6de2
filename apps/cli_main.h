// The command line's main, shared by dyadsim and dyadsim-render: registers the given
// commands, parses, runs, and maps every outcome to an exit code (README, "Exit codes").
#pragma once

#include <CLI/CLI.hpp>

#include <initializer_list>

namespace dyadsim::apps {

using AddCommand = void (*)(CLI::App&);

int run_cli(int argc, char** argv, std::initializer_list<AddCommand> commands);

}  // namespace dyadsim::apps
