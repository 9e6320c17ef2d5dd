#pragma once
// The spec of `grainwave calibrate` (YAML): case-file parameters to fit, each with its start and
// bounds, against targets — quantities of the summaries of test cases — each with a value and a
// 1σ uncertainty, and the optimiser's settings.
//
//   calibrate: castlegate                  # the calibration's name (default: the file's stem)
//   description: bond strengths against the Castlegate bands
//   parameters:                            # case-file keys in dotted form (as a sweep's)
//     law.C: {start: 6 MPa, min: 2 MPa, max: 20 MPa}
//     law.s_c: {start: 150 MPa, min: 50 MPa, max: 400 MPa}
//   targets:                               # named tests, or a file holding `targets:` (relative
//     triaxial-2MPa:                       #   to this file; its own lines in its errors)
//       case: ../verification/cases/triaxial-5MPa.yaml   # relative to the file; or inline
//       overrides: {path.stress: 2 MPa}    # the test's own case-file keys (optional)
//       peak_axial_stress: {value: 23 MPa, sigma: 2.5 MPa}
//       E50: {value: 5.5 GPa, sigma: 1.5 GPa}
//   optimiser:
//     method: levenberg-marquardt          # or dogleg
//     max_evaluations: 40                  # parameter sets evaluated, each one run per test
//     fd_step: 0.05                        # finite-difference step, a fraction of max - min
//     xtol: 0.001                          # stop: a step below xtol (max - min) in every key
//     ftol: 0.0001                         # stop: chi-square falling by less (relative)
//     gtol: 1e-6                           # stop: GSL's gradient test
//
// A test is one case run per evaluation (OUT/eval-NNNN/<test>/), every quantity it names one
// target (residual (model - value)/sigma); calibrate_quantities() lists the quantities, read from
// the run's summary.json as `grainwave sweep` reads them (verification/sweep.hpp). Everything is
// validated before anything runs: the spec's keys, every value's unit (the parameter's as the
// case-file reader reads the key), and each test's case with its overrides and the parameters at
// their start, min and max, read by the case-file reader; errors name file, line and key.
#include <string>
#include <vector>

#include "analytic/least_squares.hpp"
#include "verification/sweep_spec.hpp"

namespace grainwave::verification {

// A quantity of a case's summary that a target can name.
struct CalibrateQuantity {
  std::string name;           // "peak_axial_stress"
  std::string column;         // the sweep's summary column it is read from ("..._MPa")
  Dimension dimension;        // of the target's value and sigma
  double column_to_si = 1.0;  // the column's unit in SI (1e6 for MPa)
  std::string description;
};
const std::vector<CalibrateQuantity>& calibrate_quantities();
std::string calibrate_quantity_names();  // "peak_axial_stress, peak_differential_stress, ..."

struct CalibrateParameter {
  SweptKey key;                            // key.key "law.C", key.si_unit "Pa", key.dimension
  double start = 0.0, lo = 0.0, hi = 0.0;  // SI
  std::string start_text, min_text, max_text;
  int line = 0;
  // The value as a case file takes it, exactly (SI, shortest round-trip digits): "9000000 Pa".
  std::string case_value(double si) const;
};

struct CalibrateTest {
  std::string name;  // its run's folder in each evaluation
  SweepBase base;
  std::vector<SweepOverride> overrides;  // the test's own
  std::string file;                      // the spec or targets file that names it
  int line = 0;
};

struct CalibrateTarget {
  std::size_t test = 0;  // into CalibrateSpec::tests
  const CalibrateQuantity* quantity = nullptr;
  double value = 0.0, sigma = 0.0;  // SI
  std::string value_text, sigma_text;
  int line = 0;
  std::string label;    // "triaxial-2MPa.peak_axial_stress"
  std::string si_unit;  // "Pa", "1"
};

struct CalibrateSpec {
  std::string name, description;
  std::string file;          // the spec
  std::string targets_file;  // where the targets are: the spec, or the file it names
  std::vector<CalibrateParameter> parameters;
  std::vector<CalibrateTest> tests;
  std::vector<CalibrateTarget> targets;  // in file order, tests' quantities in theirs
  analytic::LeastSquaresOptions optimiser;
  std::string method_name;  // as given

  // The runs of one evaluation at the parameters' values `p` (SI), one per test, named
  // "<folder>/<test>". Throws ConfigError (the spec's line of the parameter) for a value the
  // case-file reader refuses.
  std::vector<SweepRun> runs_at(const std::vector<double>& p, const std::string& folder) const;
};

// Parses the spec (`text`, named `file` in errors; paths relative to its folder); throws
// ConfigError naming file, line and key.
CalibrateSpec parse_calibrate_spec(const std::string& text, const std::string& file);
CalibrateSpec load_calibrate_spec(const std::string& file);

}  // namespace grainwave::verification
