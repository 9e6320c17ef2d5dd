// The `grainwave` command: version, help, and the registered subcommands (see command.hpp).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "app/version.hpp"
#include "dem/engine/thread_waiting.hpp"

namespace grainwave::cli {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

}  // namespace

Registration::Registration(std::string name, std::string summary, Setup setup) {
  registry().push_back({std::move(name), std::move(summary), std::move(setup)});
}

namespace {
std::string& command_line_storage() {
  static std::string line;
  return line;
}
}  // namespace

const std::string& invoked_command_line() {
  return command_line_storage();
}

std::vector<Command> registered_commands() {
  std::vector<Command> commands = registry();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  return commands;
}

}  // namespace grainwave::cli

GRAINWAVE_BOUNDED_THREAD_SPINNING();

int main(int argc, char** argv) {
  using namespace grainwave::cli;
  for (int i = 0; i < argc; ++i) command_line_storage() += (i ? " " : "") + std::string(argv[i]);
  CLI::App app{
      "grainwave — static and dynamic moduli of weak sandstones (Li & Fjaer 2012): a bonded-sphere "
      "DEM engine beside effective-medium and Fjaer-model references.",
      "grainwave"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version,
               "print version, git commit, compiler and linked library versions");

  const std::vector<Command> commands = registered_commands();
  std::vector<std::pair<CLI::App*, Action>> actions;
  for (const Command& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    actions.emplace_back(sub, c.setup(*sub));
  }

  // An unknown command is refused before CLI11 sees a --help after it (which it would answer
  // with the top-level help and exit 0).
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(commands.begin(), commands.end(),
                   [&](const Command& c) { return c.name == argv[1]; })) {
    std::string allowed;
    for (const Command& c : commands) allowed += (allowed.empty() ? "" : ", ") + c.name;
    std::cerr << "grainwave: unknown command '" << argv[1] << "' (allowed: " << allowed << ")\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage line
    return 2;
  }

  if (show_version) {
    std::cout << version_text();
    return 0;
  }
  for (auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    try {
      return action();
    } catch (const UsageError& e) {
      std::cerr << "grainwave " << sub->get_name() << ": " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "grainwave " << sub->get_name() << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << app.help() << "\nno command given\n";
  return 2;
}
