#pragma once
// Text tables of a results folder with text cells (runs.csv, sweep.csv, interpretations.csv): RFC
// 4180 quoting, written and read here once. Numeric tables go through StageTable
// (results/results_folder.hpp).
#include <string>
#include <vector>

namespace grainwave::results {

// `text` as one CSV cell: quoted (with doubled quotes) where it holds a comma, a quote or a line
// break, as is otherwise.
std::string csv_cell(const std::string& text);

// The rows of a CSV text, cells unquoted; CRLF line ends read as LF.
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

}  // namespace grainwave::results
