// Calibrations (verification/calibrate.hpp): a resume that reruns exactly the runs without a
// complete result and ends on the same fit to the bit, the report of a calibration folder,
// `grainwave calibrate` refusing a bad spec before anything runs and printing its help, and the
// synthetic recovery: targets made by grainwave itself at known parameters, recovered from a
// start far off.
#include <gtest/gtest.h>

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "reports/calibrate_report.hpp"
#include "tests/cli_support.hpp"
#include "verification/calibrate.hpp"
#include "verification/calibrate_spec.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

// One specimen cache for the tests here (entries are checked on load).
const fs::path kCache = fs::temp_directory_path() / "grainwave_calibrate_test_specimens";

gv::CalibrateResult calibrate(const gv::CalibrateSpec& spec, const fs::path& out, int jobs,
                              bool resume = false) {
  gv::CalibrateOptions options;
  options.runs.out = out;
  options.runs.cache = kCache;
  options.runs.threads = 2;
  options.runs.jobs = jobs;
  options.runs.resume = resume;
  options.runs.quiet = true;
  return gv::run_calibrate(spec, options);
}

// 200 elements confined at 1 MPa, loaded to 0.3 % axial strain: well under a second a run.
const std::string kTinyCase =
    "    case:\n"
    "      specimen: {count: 200, porosity: 0.46, seed: 5, genesis: {unbalanced_force_ratio: "
    "0.02}}\n"
    "      law: {name: li-fjaer}\n"
    "      path: {type: triaxial, stress: 1 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,\n"
    "             until_strain: 0.003}\n"
    "      stages: {every_strain: 0.001}\n"
    "      numerics: {strain_measure: plates}\n";

// One parameter, two targets, four evaluations at most: the start, its Jacobian, two trials.
const gv::CalibrateSpec& tiny_spec() {
  static const gv::CalibrateSpec spec = gv::parse_calibrate_spec(
      "calibrate: tiny\n"
      "parameters:\n"
      "  law.C: {start: 5 MPa, min: 2 MPa, max: 20 MPa}\n"
      "targets:\n"
      "  low:\n" +
          kTinyCase +
          "    peak_differential_stress: {value: 9 MPa, sigma: 0.5 MPa}\n"
          "    E50: {value: 3 GPa, sigma: 0.2 GPa}\n"
          "optimiser: {max_evaluations: 4, fd_step: 0.1}\n",
      "tiny.yaml");
  return spec;
}

}  // namespace

// A calibration stopped after its evaluations, one run's summary deleted: the resumed one runs
// exactly that run again (to the same bytes, on another split of the cores), reads the others,
// and ends on the same fit, bit for bit.
TEST(Calibrate, ResumeRerunsOnlyTheMissingRunAndEndsOnTheSameFit) {
  const fs::path out = fresh_dir("grainwave_calibrate_resume");
  const gv::CalibrateResult first = calibrate(tiny_spec(), out, 2);
  ASSERT_EQ(first.evaluations.size(), 4u);
  EXPECT_EQ(first.fit.stop, grainwave::analytic::LeastSquaresResult::Stop::max_evaluations);
  EXPECT_EQ(first.runs_run, 4);
  EXPECT_EQ(first.evaluations[0].purpose, "start");
  EXPECT_EQ(first.evaluations[1].purpose, "jacobian");
  const std::string stages = read(out / "eval-0002" / "low" / "stages.csv");
  ASSERT_FALSE(stages.empty());
  const std::string csv = read(out / "evaluations.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "evaluation,purpose,law.C_Pa,low.peak_differential_stress_Pa,low.E50_Pa,chi_square,"
            "best_chi_square,runs_taken,folder");
  fs::remove(out / "eval-0002" / "low" / "summary.json");

  const gv::CalibrateResult again = calibrate(tiny_spec(), out, 1, true);
  EXPECT_EQ(again.runs_run, 1);
  EXPECT_EQ(again.runs_taken, 3);
  EXPECT_EQ(again.evaluations[1].runs_taken, 0);
  EXPECT_EQ(again.evaluations[0].runs_taken, 1);
  EXPECT_EQ(read(out / "eval-0002" / "low" / "stages.csv"), stages);
  ASSERT_EQ(again.evaluations.size(), first.evaluations.size());
  for (std::size_t i = 0; i < first.evaluations.size(); ++i) {
    EXPECT_EQ(again.evaluations[i].parameters, first.evaluations[i].parameters) << i;
    EXPECT_EQ(again.evaluations[i].model, first.evaluations[i].model) << i;
  }
  EXPECT_EQ(again.fit.parameters, first.fit.parameters);
  EXPECT_EQ(again.fit.chi_square, first.fit.chi_square);

  const nlohmann::json j = nlohmann::json::parse(read(out / "calibrate.json"));
  EXPECT_EQ(j.at("status"), "stopped");
  EXPECT_EQ(j.at("stop"), "max-evaluations");
  EXPECT_EQ(j.at("dof"), 1);
  EXPECT_EQ(j.at("parameters").at(0).at("key"), "law.C");
  EXPECT_EQ(j.at("parameters").at(0).at("value_si"), first.fit.parameters[0]);
  EXPECT_EQ(j.at("targets").size(), 2u);
  EXPECT_TRUE(j.at("targets").at(1).contains("normalised_residual"));

  const auto report = grainwave::reports::render_calibrate_report(out, out / "report");
  EXPECT_EQ(report.evaluations, 4);
  EXPECT_EQ(report.figures, 2);  // chi-square history, the parameter's path
  const std::string html = read(report.html);
  EXPECT_NE(html.find("Misfit"), std::string::npos);
  EXPECT_NE(html.find("low.E50"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  fs::remove_all(out);
}

// `grainwave calibrate`: a bad spec refused at its file, line and key with exit code 2 and no
// folder made; --check prints the plan; --help names the options.
TEST(Calibrate, CommandRefusesABadSpecAndPrintsItsHelp) {
  const fs::path dir = fresh_dir("grainwave_calibrate_cli");
  fs::create_directories(dir);
  const fs::path spec = dir / "bad.yaml";
  std::ofstream(spec) << "calibrate: bad\nparameters:\n  law.C: {start: 5 MPa, min: 2 MPa, max: "
                         "20 MPa}\ntargets:\n  low:\n" +
                             kTinyCase + "    peak: {value: 9 MPa, sigma: 0.5 MPa}\n";
  const auto r = grainwave::testing::run_grainwave("calibrate '" + spec.string() + "' --out '" +
                                                   (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(spec.string() + ":13: key 'targets.low.peak': not a quantity"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));

  const fs::path example =
      fs::path(GRAINWAVE_SOURCE_DIR) / "examples" / "calibrate-castlegate.yaml";
  const auto check =
      grainwave::testing::run_grainwave("calibrate '" + example.string() + "' --check");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("target triaxial-15MPa.peak_axial_stress: 60 MPa ± 8 MPa"),
            std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("fit law.f_b: start 0.6, in [0.2, 1.5]"), std::string::npos)
      << check.output;

  const auto help = grainwave::testing::run_grainwave("calibrate --help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  for (const char* option :
       {"--out", "--resume", "--jobs", "--threads", "--quiet", "--check", "--max-evaluations"})
    EXPECT_NE(help.output.find(option), std::string::npos) << option << " in " << help.output;
  fs::remove_all(dir);
}

// The synthetic recovery (issue 21's done-when): targets made by grainwave itself on the small
// triaxial case (verification/cases/triaxial-5MPa-small.yaml, 200 elements) at known parameters —
// the defaults, bond cohesion C = 9 MPa, friction f_b = 1.0 — peak axial stress, E50 and ν50 at 2
// and 5 MPa confinement, each run to 2.5 % axial strain; then C fitted from 5.4 MPa (40 % off).
//
// Decided before the fit was run, from a sweep of this case (C 5-13 MPa, f_b 0.6-1.4, both
// confinements): the quantities jitter between neighbouring parameter values by about ±0.4 MPa
// (peaks), ±0.02 GPa (E50) and ±0.003 (ν50) — discrete bond failures in a 200-element specimen —
// and the targets' σ are those jitters (0.5 MPa, 0.03 GPa, 0.003), so that χ² ≈ 1 per target is
// what the noise alone gives. Sensitivities to C near the truth: peaks +0.8-1.5 MPa, E50
// +0.06-0.11 GPa, ν50 +0.01-0.02 per MPa, smooth in C (E50 and ν50 monotonic over 5-13 MPa): one
// quantity alone resolves C to ~0.3 MPa. Tolerance: 10 % of the truth (0.9 MPa), ~3x that, while
// the start is 4x the tolerance away. The difference step is 10 % of the range (1.7 MPa): the
// changes it makes are 2-6x the jitter of each quantity (5 % gives ~1x for the peaks). 2.5 %
// strain: at 1.5 % the 5 MPa test's curve is still rising near the truth (peak_reached false at
// C 8.75-9.25 MPa), its "peak" then the last sample, a kink in the model as C moves.
//
// C and f_b together (a finding, not a test): from C 5.4 MPa, f_b 0.65 with these targets the fit
// ends on a valley of χ² ≈ 1.4-4 where a larger C trades for a smaller f_b (both raise the peaks;
// E50 and ν50 hardly tell them apart): C 9.33 ± 0.29 MPa, f_b 0.885 ± 0.158 (Levenberg-Marquardt,
// 17 evaluations) and C 9.42 ± 0.09 MPa, f_b 0.861 ± 0.022 (dogleg, 29), both outside 10 % in f_b
// and the second's σ too small (the covariance is the valley's noise-made local curvature; both
// before the stop on trials near rejected ones, analytic/least_squares.hpp); a
// third test at 15 MPa (noisier, ±2-3 MPa peaks) made it worse: the trust region collapsed at χ²
// 528. On this specimen f_b is not determined to 10 % by these quantities; C is.
TEST(Calibrate, SyntheticTargetsRecoverTheCohesion) {
  const fs::path out = fresh_dir("grainwave_calibrate_recovery");
  const std::string small_case =
      (fs::path(GRAINWAVE_SOURCE_DIR) / "verification" / "cases" / "triaxial-5MPa-small.yaml")
          .string();
  auto spec_with = [&](const std::vector<std::string>& values) {
    std::string text =
        "calibrate: recovery\n"
        "parameters:\n"
        "  law.C: {start: 5.4 MPa, min: 3 MPa, max: 20 MPa}\n"
        "targets:\n";
    const char* tests[] = {"triaxial-2MPa", "triaxial-5MPa"};
    const int stresses[] = {2, 5};
    for (int t = 0; t < 2; ++t)
      text += fmt::format(
          "  {}:\n    case: '{}'\n    overrides: {{path.stress: {} MPa, path.until_strain: "
          "0.025}}\n"
          "    peak_axial_stress: {{value: {} Pa, sigma: 0.5 MPa}}\n"
          "    E50: {{value: {} Pa, sigma: 0.03 GPa}}\n"
          "    nu50: {{value: {}, sigma: 0.003}}\n",
          tests[t], small_case, stresses[t], values[3 * t], values[3 * t + 1], values[3 * t + 2]);
    return text + "optimiser: {max_evaluations: 20, fd_step: 0.1, xtol: 0.005, ftol: 0.001}\n";
  };
  // The targets: the two tests run at the true cohesion.
  const gv::CalibrateSpec placeholder =
      gv::parse_calibrate_spec(spec_with({"1", "1", "0.3", "1", "1", "0.3"}), "recovery.yaml");
  gv::SweepOptions truth_options;
  truth_options.out = out / "truth";
  truth_options.cache = kCache;
  truth_options.threads = 2;
  truth_options.quiet = true;
  const gv::SweepResult truth = gv::run_sweep_runs(placeholder.runs_at({9e6}, ""), truth_options);
  ASSERT_EQ(truth.failed(), 0);
  std::vector<std::string> values;
  for (const gv::CalibrateTarget& t : placeholder.targets) {
    const double v = gv::target_model_value(t, truth.runs[t.test].summary);
    ASSERT_TRUE(std::isfinite(v)) << t.label;
    values.push_back(fmt::format("{}", v));
  }
  const gv::CalibrateSpec spec = gv::parse_calibrate_spec(spec_with(values), "recovery.yaml");
  const gv::CalibrateResult r = calibrate(spec, out / "fit", 2);
  const auto& f = r.fit;
  fmt::print("recovery: C {} ± {} MPa after {} evaluations ({}: {}), chi2 {}\n",
             f.parameters[0] / 1e6, f.uncertainty[0] / 1e6, r.evaluations.size(),
             grainwave::analytic::stop_name(f.stop), f.reason, f.chi_square);
  EXPECT_NEAR(f.parameters[0], 9e6, 0.9e6);
  EXPECT_TRUE(std::isfinite(f.uncertainty[0]));
  EXPECT_LE(r.evaluations.size(), 20u);
  fs::remove_all(out);
}
