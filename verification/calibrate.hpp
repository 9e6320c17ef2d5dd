#pragma once
// Runs a calibration (verification/calibrate_spec.hpp): bounded least squares
// (analytic/least_squares.hpp) on the residuals (model − target)/σ of every target, where one
// evaluation — one parameter set — is every test's case run once with the parameters set, and a
// Jacobian's evaluations run together, as one batch of `grainwave sweep` runs
// (run_sweep_runs, verification/sweep.hpp): several at once on the machine's cores, each run's
// results bitwise the same whatever the split, so the whole calibration is too.
//
//   OUT/eval-NNNN/<test>/   each evaluation's runs: run.yaml (the test's case with the
//                           parameters, in SI to the last digit) and the case's results
//   OUT/specimens/          the specimen cache, shared by every run
//   OUT/evaluations.csv     one row per evaluation, rewritten after each batch (calibrate_csv)
//   OUT/calibrate.json      the result (written at the end, and when a run fails)
//
// With resume, a run whose folder holds its complete result beside the same run.yaml — the same
// case with the same parameter values to the last digit — is read, not run: the optimiser is
// deterministic, so a calibration stopped at any point replays its path through the evaluations
// done and continues where it stopped.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "analytic/least_squares.hpp"
#include "verification/calibrate_spec.hpp"
#include "verification/sweep.hpp"

namespace grainwave::verification {

struct CalibrateOptions {
  SweepOptions runs;        // out, cache, threads, jobs, resume, terminal, quiet, command line
  int max_evaluations = 0;  // > 0: instead of the spec's
  bool print = true;        // a line per evaluation on stdout
};

struct CalibrateEvaluation {
  std::string name;                // eval-0001
  std::string purpose;             // start, trial, jacobian
  std::vector<double> parameters;  // SI
  std::vector<double> model;       // per target, SI
  double chi_square = 0.0;
  int runs_taken = 0;  // read from an earlier calibration's folders
};

struct CalibrateResult {
  analytic::LeastSquaresResult fit;
  std::vector<CalibrateEvaluation> evaluations;
  std::vector<double> model;  // at the best point, per target
  std::string best;           // its evaluation's name
  int jobs = 1, threads_per_run = 1;
  int runs_run = 0, runs_taken = 0;
  double wall_seconds = 0.0;
};

// A run of the calibration failed, or its summary lacks a target's quantity; calibrate.json and
// evaluations.csv say so and hold what was evaluated.
class CalibrateFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

CalibrateResult run_calibrate(const CalibrateSpec& spec, const CalibrateOptions& options);

// "eval-0001": an evaluation's folder name (wider for budgets past 9999).
std::string evaluation_name(std::size_t index, int max_evaluations);

// OUT/evaluations.csv's text. Columns: `evaluation`, `purpose` (start, trial, jacobian), each
// parameter in SI with its unit (`law.C_Pa`), each target's model value in SI
// (`triaxial-2MPa.peak_axial_stress_Pa`), `chi_square`, `best_chi_square` (the least so far of
// the start and the trials: the optimiser's path), `runs_taken`, `folder`.
std::string calibrate_csv(const CalibrateSpec& spec, const std::vector<CalibrateEvaluation>& evals);

// A target's model value (SI) from a run's summary.json; NaN when the summary lacks it.
double target_model_value(const CalibrateTarget& target, const nlohmann::json& summary);

}  // namespace grainwave::verification
