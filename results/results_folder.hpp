#pragma once
// The results folder: the schema that `verification` writes and
// `reports` reads. Column names carry their units (`sigma_z_MPa`, `E_static_GPa`).
//
//   DIR/manifest.json        provenance: schema_version, version, commit, command line, CPU,
//                            suite, seeds, threads, timings
//   DIR/checks.json          {schema_version, checks: [{id, case, quantity, measured, expected,
//                            tolerance, pass, detail, gating, ensemble: {rule, n, sd, ci95,
//                            values, members}}]}
//   DIR/<case>/summary.json  the case's specimen, segments and numerics, with schema_version
//   DIR/<case>/stages.csv    one row per stage (columns: docs/stages-columns.md)
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace grainwave::results {

// The version of the results folder's JSON files (manifest, checks, summary); raised when a
// field changes meaning. 2: checks.json became {schema_version, checks}.
inline constexpr int kResultsSchemaVersion = 2;

// One cross-check: a measured number against an expectation with a tolerance.
struct Check {
  std::string id;  // e.g. "lattice-waves.vp"
  std::string case_name;
  std::string quantity;  // what was measured, with unit: "Vp (m/s)"
  double measured = 0.0;
  double expected = 0.0;
  // How `measured` is compared with `expected`.
  enum class Kind { relative, absolute, at_least, at_most } kind = Kind::relative;
  double tolerance = 0.0;
  std::string detail;  // a sentence saying what the check means
  // What it tests (verification/check_category.hpp): paper, calibration, software, diagnostic;
  // for paper, the paragraph ("[74]"). Diagnostic checks are not gating.
  std::string category = "software", paragraph = "";
  // The [I] reading (suite `readings:`, verification/readings.hpp) the check was run under; "" if
  // the suite has none. Its id is then "<check>@<reading>".
  std::string reading = "";
  // A declared deviation (check_category.hpp): its reason and evidence; "" for other checks.
  std::string deviation_reason = "", deviation_evidence = "";
  // Whether a failure of this check fails the run: gating and not a declared deviation.
  bool decides() const { return gating && deviation_reason.empty(); }
  // A check decided on a seed ensemble (SuiteOptions::seeds): `measured` is the mean over the
  // members, each an independently generated specimen; the members' own checks are listed
  // beside it with gating false.
  struct Ensemble {
    enum class Rule {
      mean,
      interval
    } rule = Rule::mean;                     // what must pass: the mean, or both
                                             // ends of its 95 % interval
    std::vector<double> values;              // per member; NaN: not measured
    std::vector<std::string> members;        // the members' case names
    double sd = 0.0, low = 0.0, high = 0.0;  // spread, 95 % interval of the mean
  };
  // Shared, not optional: GCC 12 warns of a maybe-uninitialized std::optional copy in -O3.
  std::shared_ptr<const Ensemble> ensemble = nullptr;
  bool gating = true;  // false: reported, but does not decide the run (an ensemble's member)
  bool pass() const;
  bool value_passes(double value) const;  // `value` against the expectation
  std::string expectation() const;        // "2739 ± 1 %", "≥ 0.95", ...
  // An ensemble check's spread, "mean of 5, sd 0.0051, 95 % [0.978, 0.990]"; "" for others.
  std::string ensemble_summary() const;
};

nlohmann::json to_json(const Check& check);
Check check_from_json(const nlohmann::json& j);  // throws std::runtime_error on a bad entry

void write_checks(const std::filesystem::path& file, const std::vector<Check>& checks);
std::vector<Check> read_checks(const std::filesystem::path& file);

// The whole of a text file; std::runtime_error naming it if it cannot be read or is not a
// regular file (a folder or a device).
std::string read_text_file(const std::filesystem::path& file);

// What is wrong with a case's summary.json (verification/case_runner.cpp writes it) for its
// readers, or "" if nothing: a map whose `path` (where present) is a text, `numerics` a map with
// numbers for gauge_elements and gauge_margin_mm, `segments` a list of maps, and each segment's
// `end_stress_MPa` (where present) three numbers. The answer names the key, e.g.
// "segments[2].end_stress_MPa: expected 3 numbers, got []".
std::string summary_problem(const nlohmann::json& summary);

// A summary.json read, parsed and checked by summary_problem(); std::runtime_error "FILE: what"
// otherwise.
nlohmann::json read_summary(const std::filesystem::path& file);

// A table of numbers with named columns, written as CSV (%.17g, so values round-trip).
// a / b where both are finite and b is non-zero; NaN otherwise (a ratio of measured cells).
inline double finite_ratio(double a, double b) {
  return std::isfinite(a) && std::isfinite(b) && b != 0.0
             ? a / b
             : std::numeric_limits<double>::quiet_NaN();
}

class StageTable {
 public:
  explicit StageTable(std::vector<std::string> columns);
  void add_row(const std::vector<double>& values);  // one value per column; NaN = not measured
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_.size(); }
  std::vector<double> column(const std::string& name) const;  // throws if unknown
  bool has_column(const std::string& name) const;
  // The column, or NaN in every row where the table has no such column.
  std::vector<double> column_or_nan(const std::string& name) const;
  std::string to_csv() const;
  // Leading lines starting with '#' (a trace file's metadata) are skipped.
  static StageTable from_csv(const std::string& text, const std::string& source);
  static StageTable read(const std::filesystem::path& file);
  void write(const std::filesystem::path& file) const;  // atomically

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace grainwave::results
