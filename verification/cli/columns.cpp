// `grainwave columns [--out FILE]`: the stages.csv column dictionary (docs/stages-columns.md),
// generated from the names the writer uses (verification/column_dictionary.hpp).
#include <fmt/core.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "verification/cli/command.hpp"
#include "verification/column_dictionary.hpp"

namespace grainwave::cli {
namespace {

const Registration kColumns{
    "columns",
    "print the stages.csv column dictionary (every column a case writes, with its unit, symbol "
    "and meaning) as Markdown",
    [](CLI::App& sub) -> Action {
      auto out = std::make_shared<std::string>();
      sub.add_option("--out", *out, "write it to this file instead of standard output");
      return [out]() -> int {
        const std::string md = grainwave::verification::stage_columns_markdown();
        if (out->empty()) {
          std::cout << md;
          return 0;
        }
        std::ofstream f(*out, std::ios::binary);
        f << md;
        f.close();
        if (!f) throw UsageError(*out + ": cannot write the column dictionary");
        fmt::print("columns: {} entries -> {}\n",
                   grainwave::verification::stage_column_dictionary().size(), *out);
        return 0;
      };
    }};

}  // namespace
}  // namespace grainwave::cli
