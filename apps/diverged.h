// Divergence in a multi-trial command is reported as dyadsim trial reports it: named
// first, with exit code 3.
#pragma once

#include <CLI/CLI.hpp>

#include <iostream>
#include <string_view>

#include "experiment/experiment.h"

namespace dyadsim::apps {

// Runs f; a divergence that stopped the run (experiment::DivergedError) is printed as
// "dyadsim COMMAND: ..." and becomes exit code 3.
template <class F>
auto exit_3_on_divergence(std::string_view command, F&& f) {
  try {
    return f();
  } catch (const experiment::DivergedError& e) {
    std::cerr << "dyadsim " << command << ": " << e.what() << '\n';
    throw CLI::RuntimeError(3);
  }
}

}  // namespace dyadsim::apps
