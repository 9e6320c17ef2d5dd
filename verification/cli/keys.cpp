// `grainwave keys [--out FILE]`: the case-file key reference (docs/case-keys.md), generated from
// the case reader itself (verification/key_reference.hpp).
#include <fmt/core.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "verification/cli/command.hpp"
#include "verification/key_reference.hpp"

namespace grainwave::cli {
namespace {

const Registration kKeys{
    "keys",
    "print the case-file key reference (every key of `grainwave run`'s case files, with units, "
    "bounds and defaults) as Markdown",
    [](CLI::App& sub) -> Action {
      auto out = std::make_shared<std::string>();
      sub.add_option("--out", *out, "write it to this file instead of standard output");
      return [out]() -> int {
        const std::string md = grainwave::verification::case_key_reference_markdown();
        if (out->empty()) {
          std::cout << md;
          return 0;
        }
        std::ofstream f(*out, std::ios::binary);
        f << md;
        f.close();
        if (!f) throw UsageError(*out + ": cannot write the key reference");
        fmt::print("keys: {} keys -> {}\n", grainwave::verification::case_key_reference().size(),
                   *out);
        return 0;
      };
    }};

}  // namespace
}  // namespace grainwave::cli
