// dyadsim-render: `dyadsim render`, which dyadsim runs in its place (dyadsim.cpp). The only
// program that links OSMesa.
#include "apps/cli_main.h"
#include "apps/commands.h"

int main(int argc, char** argv) { return dyadsim::apps::run_cli(argc, argv, {dyadsim::apps::add_render_command}); }
