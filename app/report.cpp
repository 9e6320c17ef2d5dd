// `grainwave report DIR`: (re)renders the report of a stored results folder, or of a
// calibration's folder (calibrate.json; reports/calibrate_report.hpp).
#include <fmt/core.h>

#include <memory>
#include <string>

#include <filesystem>

#include "app/command.hpp"
#include "reports/calibrate_report.hpp"
#include "reports/results_report.hpp"

namespace {

const grainwave::cli::Registration kReport{
    "report", "(re)render the report of a stored results folder: DIR/report/index.html + report.md",
    [](CLI::App& sub) -> grainwave::cli::Action {
      auto dir = std::make_shared<std::string>();
      sub.add_option(
             "DIR", *dir,
             "results folder (manifest.json, checks.json, <case>/stages.csv), or a calibration's "
             "(calibrate.json, evaluations.csv)")
          ->required();
      return [dir]() -> int {
        if (std::filesystem::exists(std::filesystem::path(*dir) / "calibrate.json")) {
          grainwave::reports::CalibrateReportSummary c;
          try {
            c = grainwave::reports::render_calibrate_report(*dir,
                                                            std::filesystem::path(*dir) / "report");
          } catch (const grainwave::reports::CalibrateFolderError& e) {
            throw grainwave::cli::UsageError(e.what());
          }
          fmt::print("report: {} (calibration, {} evaluations, {} figures)\n", c.html.string(),
                     c.evaluations, c.figures);
          fmt::print("        {}\n", c.markdown.string());
          return 0;
        }
        grainwave::reports::ReportSummary s;
        try {
          s = grainwave::reports::render_results_report(*dir);
        } catch (const grainwave::reports::ResultsFolderError& e) {
          throw grainwave::cli::UsageError(e.what());
        }
        fmt::print("report: {} ({} case{}, {} figures, {} checks, {} failed)\n", s.html.string(),
                   s.cases, s.cases == 1 ? "" : "s", s.figures, s.checks, s.failed_checks);
        fmt::print("        {}\n", s.markdown.string());
        return 0;
      };
    }};

}  // namespace
