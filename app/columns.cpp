// `grainwave columns [--out FILE]`: the stages.csv column dictionary (docs/stages-columns.md),
// generated from the names the writer uses (results/column_dictionary.hpp).
#include <fmt/core.h>

#include <string>

#include "app/command.hpp"
#include "results/column_dictionary.hpp"

namespace grainwave::cli {
namespace {

const Registration kColumns{
    "columns",
    "print the stages.csv column dictionary (every column a case writes, with its unit, symbol "
    "and meaning) as Markdown",
    generated_document(grainwave::results::stage_columns_markdown, "column dictionary",
                       [](const std::string& file) {
                         return fmt::format("columns: {} entries -> {}",
                                            grainwave::results::stage_column_dictionary().size(),
                                            file);
                       })};

}  // namespace
}  // namespace grainwave::cli
