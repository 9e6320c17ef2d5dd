#pragma once
// Subcommands of `grainwave`. Each lives in its own file in this folder and registers itself:
//
//   namespace { const grainwave::cli::Registration kPick{"pick", "picks arrivals in a CSV",
//       [](CLI::App& sub) { ...add options...; return [&]() -> int { ...run...; }; }}; }
//
// The setup function adds options to the subcommand and returns the action run after parsing.
// Exit codes: 0 success, 1 a run that failed, 2 bad usage or bad input (throw UsageError).
#include <CLI/CLI.hpp>

#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainwave::cli {

// Bad input from the user (a value, a file): printed as "grainwave CMD: message", exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// --threads: a whole number from 0 (all cores) to 1024, said so when it is not (CLI11's own
// range check prints the largest double).
inline CLI::Validator thread_count() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::size_t used = 0;
        long n = -1;
        try {
          n = std::stol(value, &used);
        } catch (const std::exception&) {
        }
        if (used != value.size() || n < 0 || n > 1024)
          return "'" + value +
                 "' is not a thread count: give a whole number from 0 (all cores) "
                 "to 1024";
        return {};
      },
      "THREADS");
}

// An option's old spelling, kept only to refuse it with the new one: "--E0: renamed: use --e0".
inline void renamed_option(CLI::App& sub, const std::string& old_name,
                           const std::string& new_name) {
  sub.add_option_function<std::string>(old_name,
                                       [old_name, new_name](const std::string&) {
                                         throw CLI::ValidationError(old_name,
                                                                    "renamed: use " + new_name);
                                       })
      ->group("");  // hidden from --help
}

// The command line this process was started with, words joined by spaces (for manifests).
const std::string& invoked_command_line();

using Action = std::function<int()>;
using Setup = std::function<Action(CLI::App&)>;

struct Command {
  std::string name;
  std::string summary;
  Setup setup;
};

// The setup of a command that prints a document generated from the code (`grainwave keys`,
// `grainwave columns`) or, with --out FILE, writes it there and prints `written(FILE)`. A file
// that cannot be written is a UsageError naming `what`.
inline Setup generated_document(std::function<std::string()> text, std::string what,
                                std::function<std::string(const std::string&)> written) {
  return [=](CLI::App& sub) -> Action {
    auto out = std::make_shared<std::string>();
    sub.add_option("--out", *out, "write it to this file instead of standard output");
    return [=]() -> int {
      const std::string md = text();
      if (out->empty()) {
        std::cout << md;
        return 0;
      }
      std::ofstream f(*out, std::ios::binary);
      f << md;
      f.close();
      if (!f) throw UsageError(*out + ": cannot write the " + what);
      std::cout << written(*out) << '\n';
      return 0;
    };
  };
}

// All registered commands, sorted by name (static registration order is unspecified).
std::vector<Command> registered_commands();

struct Registration {
  Registration(std::string name, std::string summary, Setup setup);
};

}  // namespace grainwave::cli
