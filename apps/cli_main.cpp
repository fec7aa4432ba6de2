// The command line's main (cli_main.h): one parse, one exit code per outcome.
//
// Exit codes (README, "Exit codes"): 0 success, --help and --version; 1 regress found a
// change; 2 bad input of any kind (a usage error, a bad scenario, an unreadable file);
// 3 the simulation diverged or is unstable; others as each command documents.
#include "apps/cli_main.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>
#include <string>

#include "apps/provenance.h"
#include "scenarios/scenario.h"

namespace dyadsim::apps {

namespace {

constexpr int kBadInput = 2;

// The subcommands' names, comma-separated.
std::string command_list(const CLI::App& app) {
  std::string out;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; }))
    out += (out.empty() ? "" : ", ") + c->get_name();
  return out;
}

bool is_command(const CLI::App& app, const std::string& name) {
  return !app.get_subcommands([&](const CLI::App* c) { return c->check_name(name); }).empty();
}

// A message with every word longer than an echoed value may be cut (the option values
// CLI11 and the commands quote) cut like one.
std::string clip_words(const std::string& message) {
  std::string out, word;
  std::istringstream in(message);
  for (char c; in.get(c);) {
    if (c == ' ' || c == '\n') {
      out += scenarios::clip_value(word) + c;
      word.clear();
    } else {
      word += c;
    }
  }
  return out + scenarios::clip_value(word);
}

}  // namespace

int run_cli(int argc, char** argv, std::initializer_list<AddCommand> commands) {
  CLI::App app{"dyadsim: haptic co-manipulation testbed (Roche & Saint-Bauzel)"};
  app.require_subcommand(1);
  set_command_line(argc, argv);
  app.set_version_flag("--version", version_line());
  for (const AddCommand add : commands) add(app);
  auto usage_error = [&](const std::string& message) {
    std::cerr << "dyadsim: " << clip_words(message) << "\nRun with --help for more information.\n";
    return kBadInput;
  };
  // The first word names a command; CLI11 alone would only say that one is required.
  if (argc > 1 && argv[1][0] != '-' && !is_command(app, argv[1]))
    return usage_error("unknown command '" + std::string(argv[1]) + "'; the commands are " + command_list(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that reported its own outcome (1, 3, ...)
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();
    if (e.get_name() == "RequiredError" && app.get_subcommands().empty())
      message += "; the commands are " + command_list(app);
    return usage_error(message);  // every usage error exits 2, not CLI11's 104-114
  } catch (const std::exception& e) {
    std::cerr << "dyadsim: " << clip_words(e.what()) << '\n';
    return kBadInput;
  }
  return 0;
}

}  // namespace dyadsim::apps
