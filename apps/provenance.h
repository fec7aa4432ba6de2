// What produced an output: dyadsim's version, the git commit it was built from ("unknown"
// outside a git checkout, e.g. from a tarball) and the command line that ran.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace dyadsim::apps {

std::string version_line();                     // "dyadsim 0.1.0 (commit 0572421)"
void set_command_line(int argc, char** argv);   // once, from main
// {"dyadsim_version": version_line(), "command_line": "dyadsim trial ..."}
nlohmann::ordered_json provenance();

}  // namespace dyadsim::apps
