#pragma once
// Cross-case checks (issue 9, cross-checks 6-9): observations of the paper that compare tests
// with each other — trends with confinement, the effect of the initial stress, the Mohr–Coulomb
// envelope of the peaks, Fjær's model calibrated on some tests predicting another. A suite lists
// them after its cases:
//
//   comparisons:
//     - id: triaxial.crack-onset-later
//       measure: ratio                  # see comparison_measure_names() below
//       quantity: crack_onset_axial_strain
//       cases: [triaxial-2MPa, triaxial-15MPa]
//       at_least: 1                     # or equals + relative|absolute, at_most (as case checks)
//       detail: one sentence saying what it means
//
// Measures (q = a `stress-path` quantity of each listed case, in list order):
//   ratio            q(b) / q(a)                       two cases
//   difference       q(b) − q(a)                       two cases
//   rising           min over successive cases of q(i+1) − q(i)   (> 0: rises along the list)
//   falling          min over successive cases of q(i) − q(i+1)   (> 0: falls along the list)
//   ratio_at_equal   mean over the last-segment stages of b of column(b)/column(a), with a's
//                    column interpolated linearly in `at_equal` (a stage column) and only where
//                    b's at_equal lies within a's range: e.g. Vs at equal axial stress (Fig 18)
//   mohr_coulomb_friction_angle_deg, mohr_coulomb_cohesion_MPa
//                    least squares σ_1,peak = UCS + N_φ σ_3 over the cases (analytic/fits.hpp):
//                    σ_1 the peak axial stress, σ_3 the lateral stress at the end of the last
//                    segment (servo-held); the detail reports both parameters and UCS
//   fjaer_prediction_error
//                    cases [hydrostatic, calibration triaxial, predicted triaxial]: Fjær's model
//                    (docs/theory.md §4) with the hydrostatic test's dynamic moduli, its 1/P_0,
//                    P_1, D fitted on the hydrostatic test's strains and the calibration test's
//                    σ_z–ε_z to its peak (β_d = 1.5, docs/theory.md §4.5), predicts the third
//                    test's E_static (eq 17) up to its peak: RMS(E_model − E_DEM) / max E_DEM;
//                    stages past the model's collapse (its σ_z → 0 when it peaks much earlier)
//                    count with E_model = 0
//   fjaer_prediction_error_own_moduli
//                    the same calibration; the prediction runs on the predicted test's own
//                    E_d(σ_z), ν_d(σ_z) from its probed stages up to its peak
//   fjaer_hydrostatic_fit
//                    one hydrostatic case (cross-check 5): Fjær's model with the case's dynamic
//                    moduli and 1/P_0, P_1 fitted on its (ε_z, ε_h) against σ_m (D at its
//                    docs/theory.md §4.5 default, β_d = 1.5: no deviatoric strain to fit them on):
//                    RMS(ε_v,model − ε_v,DEM) over the largest |ε_v,DEM| of the loading stages;
//                    the detail gives the fitted parameters and the K_static misfit
//
// The checks are evaluated from the results folder (DIR/<case>/stages.csv and summary.json), so
// they work on resumed cases too. A case that did not complete fails every comparison naming it.
// Curves behind a comparison go to DIR/comparisons/<id>.csv (first column the abscissa), which
// the report draws: the Fjær prediction's E_static(ε_z) beside the DEM's.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analytic/fits.hpp"
#include "results/results_folder.hpp"
#include "verification/check_category.hpp"
#include "verification/config.hpp"

namespace grainwave::verification {

// The measures a comparison may name (the table in verification/cross_case_checks.cpp).
const std::vector<std::string>& comparison_measure_names();

struct ComparisonSpec {
  std::string id, measure, quantity, column, at_equal, detail;
  // ratio_at_equal with `relative_to` (another column): |R(column) − 1|/|R(relative_to) − 1|, how
  // much more or less one column differs between the cases than the other (¶78: Vp against Vs).
  std::string relative_to;
  CheckCategory category;
  std::vector<std::string> cases;
  // The reading it runs under (verification/readings.hpp; "" if none) and, for a seed ensemble's
  // member k, ".member<k>": the suffix of its curves' file comparisons/<id><suffix>.csv.
  std::string reading, member;
  results::Check::Kind kind = results::Check::Kind::at_least;
  double expected = 0.0, tolerance = 0.0;
};

// Reads the suite's `comparisons` list (empty if absent). `case_kinds` maps each case name of the
// suite to its kind; comparisons may only name `stress-path` cases. Throws ConfigError (file,
// line, key) for unknown keys, measures, quantities, columns or case names.
std::vector<ComparisonSpec> parse_comparisons(const ConfigSection& root,
                                              const std::map<std::string, std::string>& case_kinds);

// One finished `stress-path` case as stored in its results folder.
struct StressPathResult {
  results::StageTable stages;
  nlohmann::json summary;
  static StressPathResult read(const std::filesystem::path& case_dir);
};

// Evaluates the comparisons from DIR/<case>/; `failed` maps the cases that did not complete to
// their error. One Check per comparison (case = the case names joined by ", ").
// The case names of a comparison: "a, b" (its `cases` key; Check::case_name of its check).
std::vector<std::string> split_names(const std::string& text);
std::string join_names(const std::vector<std::string>& names);

std::vector<results::Check> evaluate_comparisons(const std::vector<ComparisonSpec>& comparisons,
                                                 const std::filesystem::path& results_dir,
                                                 const std::map<std::string, std::string>& failed);

// The measure of one comparison on loaded cases (in the comparison's order); `note` receives the
// numbers behind it (for the check's detail), `curves` (if given) the table behind it, if any.
// Throws std::runtime_error when it cannot be taken.
double comparison_value(const ComparisonSpec& spec, const std::vector<StressPathResult>& cases,
                        std::string& note, std::optional<results::StageTable>* curves = nullptr);

// Cross-check 8: Fjær's model calibrated on a hydrostatic test and a triaxial test of the DEM,
// predicting another triaxial test's E_static curve.
struct FjaerPrediction {
  analytic::FjaerFit fit;
  std::vector<double> axial_strain;      // the predicted test's deviatoric stages to its peak
  std::vector<double> e_static_dem;      // Pa
  std::vector<double> e_static_model;    // Pa
  double relative_rms_error = 0.0;       // RMS(E_model − E_DEM) / max E_DEM
  double peak_axial_stress_dem = 0.0;    // Pa
  double peak_axial_stress_model = 0.0;  // Pa (NaN if the model peaks beyond 5 % strain)
  int stages_beyond_model = 0;  // DEM stages past the model's collapse (σ_z → 0): E_model = 0
  // The same prediction with D from q = 1 at the calibration test's peak instead of fitted.
  double peak_matched_d = 0.0;  // √Pa
  double peak_matched_relative_rms_error = 0.0;
};
// A start for fit_fjaer inside the model's domain: D from q = 1 at the calibration test's peak
// uses the DEM's strains, and the model, straining differently, may collapse (σ_z → 0) before
// that peak; from a start where every residual is the out-of-domain constant the fit cannot move
// (GSL stops at its first iteration: the paper suite, D = 348 √MPa). D is lowered in steps of
// 0.8 (a later failure) until the model runs through every record, at most 30 times.
analytic::FjaerParameters feasible_start(analytic::FjaerParameters initial,
                                         const analytic::DynamicModuli& dynamic,
                                         const std::vector<analytic::FjaerRecord>& records);

// Cross-check 5: Fjær's model fitted on the hydrostatic test alone (1/P_0, P_1 free).
struct FjaerHydrostaticFit {
  analytic::FjaerFit fit;
  std::vector<double> sigma_m;                       // Pa, the loading stages after the first
  std::vector<double> k_static_dem, k_static_model;  // Pa (NaN where the DEM has none)
  double relative_rms_error = 0.0;     // RMS(ε_v,model − ε_v,DEM) / max |ε_v,DEM|
  double k_static_relative_rms = 0.0;  // RMS(K_model/K_DEM − 1) over the stages with K_DEM
};
FjaerHydrostaticFit fit_fjaer_on_hydrostatic(const StressPathResult& hydrostatic);

// The dynamic moduli the prediction runs on: the hydrostatic test's E_d(σ_m), ν_d(σ_m) (those
// the model was calibrated with), or the predicted test's own, E_d(σ_z), ν_d(σ_z) of its probed
// stages up to its peak (issue 20: the model fed what the test itself measures).
enum class PredictionModuli { hydrostatic, own };
FjaerPrediction predict_triaxial_with_fjaer(
    const StressPathResult& hydrostatic, const StressPathResult& calibration,
    const StressPathResult& target, PredictionModuli moduli = PredictionModuli::hydrostatic);

}  // namespace grainwave::verification
