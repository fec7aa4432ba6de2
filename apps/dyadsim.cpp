// dyadsim: the command line. Each subcommand lives in its own file (apps/cmd_*.cpp),
// parses its options, calls the libraries and writes files; cli_main.cpp parses and maps
// the outcome to an exit code.
//
// `render` is a program of its own, dyadsim-render beside this one (render_main.cpp):
// OSMesa brings LLVM, whose loading every other command would pay: `dyadsim --version`
// takes 25 ms of CPU without it, 83 ms with it (a 120 s HFOP trial, 0.2 s).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "apps/cli_main.h"
#include "apps/commands.h"

namespace {

constexpr char kRenderProgram[] = "dyadsim-render";
constexpr int kCouldNotRun = 2;

// `dyadsim render ...` becomes dyadsim-render with the very same arguments, in the same
// process: its pid, signals, output and exit code are the command's.
int run_render(char** argv) {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / kRenderProgram;
  ::execv(program.c_str(), argv);
  std::cerr << "dyadsim: render runs " << program.string() << ", which could not be started: " << std::strerror(errno)
            << '\n';
  return kCouldNotRun;
}

// Listed with the others; the command itself is dyadsim-render's.
void add_render_entry(CLI::App& app) {
  app.add_subcommand("render", "Run one trial and render what its subjects saw (OSMesa, no display needed; "
                               "dyadsim render --help says more)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "render") return run_render(argv);
  using namespace dyadsim::apps;
  return run_cli(argc, argv,
                 {add_probe_command, add_task_command, add_trial_command, add_scenario_command, add_reproduce_command,
                  add_robot_command, add_human_command, add_render_entry, add_calibrate_command, add_batch_command,
                  add_sweep_command, add_merge_command, add_regress_command});
}
