#pragma once
// Renders a results folder (results/results_folder.hpp) into DIR/report/index.html + report.md
// with figures/*.svg (+ the .csv and .gp behind each), so `grainwave report DIR` works on any
// stored run. Reads files only.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace grainwave::reports {

// The folder is not a results folder, or a file in it is malformed (a user error, exit 2).
class ResultsFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReportSummary {
  std::filesystem::path html, markdown;
  int cases = 0;
  int figures = 0;
  int checks = 0;
  int failed_checks = 0;
};

// Throws ResultsFolderError naming the file when the folder is not a results folder (no
// checks.json and no <case>/stages.csv) or a file in it is malformed; std::runtime_error when a
// figure cannot be rendered.
ReportSummary render_results_report(const std::filesystem::path& results_dir);

}  // namespace grainwave::reports
