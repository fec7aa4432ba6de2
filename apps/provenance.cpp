#include "apps/provenance.h"

#include "apps/version.h"

namespace dyadsim::apps {

namespace {
std::string& command_line() {
  static std::string line;
  return line;
}
}  // namespace

std::string version_line() { return std::string("dyadsim ") + DYADSIM_VERSION + " (commit " + DYADSIM_GIT_COMMIT + ")"; }

void set_command_line(int argc, char** argv) {
  std::string& line = command_line();
  line.clear();
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + std::string(i ? argv[i] : "dyadsim");
}

nlohmann::ordered_json provenance() { return {{"dyadsim_version", version_line()}, {"command_line", command_line()}}; }

}  // namespace dyadsim::apps
