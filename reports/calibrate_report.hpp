#pragma once
// The report of a calibration (`grainwave calibrate`, verification/calibrate.hpp), made from its
// folder's calibrate.json and evaluations.csv alone: DIR/index.html and DIR/report.md with
// DIR/figures/*.svg. The fitted parameters with their 1σ and bounds, the misfit of every target
// (model, target, σ, normalised residual), the χ² of every evaluation with the optimiser's path
// (the least χ² so far of the start and the trial steps), and each parameter's path.
#include <filesystem>
#include <stdexcept>

namespace grainwave::reports {

// calibrate.json or evaluations.csv missing or not a calibration's (a user error).
class CalibrateFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CalibrateReportSummary {
  std::filesystem::path html, markdown;
  int evaluations = 0, figures = 0;
};

// Throws CalibrateFolderError for a folder that is no calibration's, std::runtime_error when
// gnuplot fails.
CalibrateReportSummary render_calibrate_report(const std::filesystem::path& folder,
                                               const std::filesystem::path& dir);

}  // namespace grainwave::reports
