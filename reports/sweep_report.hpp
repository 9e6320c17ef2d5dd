#pragma once
// The report of a sweep (`grainwave sweep`, verification/sweep.hpp), made from its sweep.csv
// alone: DIR/index.html and DIR/report.md with DIR/figures/*.svg (+ the .csv and .gp behind
// each). For every swept numeric parameter other than the specimen seed, the headline
// quantities (peak differential stress, E50, ν50, peak strain, cracks, genesis porosity) against
// it, one series per combination of the other parameters; where runs differ only in their seed
// the figure shows each run, the mean and the min–max envelope of the ensemble, and a table
// lists n, mean, min and max. A sweep over seeds only shows the quantities against the seed.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainwave::reports {

// sweep.csv is missing or not a sweep's table (a user error).
class SweepTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// sweep.csv as text cells, the parameters told apart from the quantities.
struct SweepTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // A swept key: its text column and, where it is a number, its SI column and unit.
  struct Parameter {
    std::string key, unit;
    int text_column = -1, si_column = -1;
  };
  std::vector<Parameter> parameters;          // the columns between `run` and `status`
  int column(const std::string& name) const;  // -1 if absent
};

// Throws SweepTableError naming the file.
SweepTable read_sweep_table(const std::filesystem::path& sweep_csv);

struct SweepReportSummary {
  std::filesystem::path html, markdown;
  int runs = 0, completed = 0, figures = 0;
};

// Throws SweepTableError for a bad sweep.csv, std::runtime_error when gnuplot fails.
SweepReportSummary render_sweep_report(const std::filesystem::path& sweep_csv,
                                       const std::filesystem::path& dir);

}  // namespace grainwave::reports
