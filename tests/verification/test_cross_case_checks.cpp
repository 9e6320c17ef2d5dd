// Cross-case checks (verification/cross_case_checks.hpp): validated with the suite (file, line,
// key), and every measure taken on synthetic results whose answer is known by construction —
// ratios and trends of case quantities, a velocity ratio at equal axial stress, the Mohr–Coulomb
// envelope of exact peaks, and Fjær's model calibrated on its own output predicting its own
// third test (cross-check 8: the error must vanish).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include "analytic/fjaer_model.hpp"
#include "common/nan.hpp"
#include "results/stage_columns.hpp"
#include "tests/verification/suite_test_support.hpp"
#include "verification/cross_case_checks.hpp"
#include "verification/suite.hpp"

namespace gv = grainwave::verification;
namespace ga = grainwave::analytic;
namespace c = grainwave::results::columns;
namespace fs = std::filesystem;

namespace {

using grainwave::kNaN;

std::string stress_path_case(const std::string& name) {
  return "  - name: " + name + R"(
    kind: stress-path
    case:
      name: x
      specimen: {count: 50, radius_min: 0.4 mm, radius_max: 0.6 mm, porosity: 0.46}
      law: {name: li-fjaer}
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.2 /s,
             until_strain: 0.01}
    checks: [{id: )" +
         name + R"(.bonds, category: software, quantity: bonds, at_least: 0, detail: d}]
)";
}

std::string suite_text(const std::string& comparisons) {
  return "suite: s\ncases:\n" + stress_path_case("t2") + stress_path_case("t5") +
         stress_path_case("t15") + R"(  - name: loops
    kind: contact-loops
    steps_per_segment: 50
    checks: [{id: loops.f, category: software, quantity: max_normal_force_error, at_most: 1, detail: d}]
comparisons:
)" + comparisons;
}

const char* kRatio = R"(  - id: onset
    category: software
    measure: ratio
    quantity: crack_onset_axial_strain
    cases: t2, t15
    at_least: 1
    detail: later onset
)";

using grainwave::verification::testing::error_of;
using grainwave::verification::testing::replace;

// A triaxial result: a hydrostatic segment to `confining`, then deviatoric stages (ε_z from the
// segment start, σ_z, ε_h, E_static; cracks), with the summary's peak, E_50, ν_50.
struct Row {
  double eps_z, sigma_z, eps_h, e_static, cracks;
  double vs = kNaN;
};
gv::StressPathResult triaxial(double confining, const std::vector<Row>& rows, double peak,
                              double e50, double nu50, double peak_strain, double origin_z = 0.002,
                              double origin_h = 0.002) {
  grainwave::results::StageTable t({"segment", c::kSigmaX, c::kSigmaY, c::kSigmaZ, c::kSigmaMean,
                                    c::kEpsX, c::kEpsY, c::kEpsZ, c::kKStatic, c::kEStatic,
                                    c::kNuStatic, c::kCoordination, "cracks_total", c::kVs});
  t.add_row({0, confining, confining, confining, confining, origin_h, origin_h, origin_z, 1.0, kNaN,
             kNaN, 5.0, 0, kNaN});
  for (const Row& r : rows)
    t.add_row({1, confining, confining, r.sigma_z, (r.sigma_z + 2 * confining) / 3,
               origin_h + r.eps_h, origin_h + r.eps_h, origin_z + r.eps_z, kNaN, r.e_static, 0.2,
               5.0, r.cracks, r.vs});
  nlohmann::json s = {{"cracks_total", rows.back().cracks},
                      {"cracks_by_mode", {{"tensile", 0}, {"compressive", 0}, {"shear", 0}}},
                      {"specimen", {{"bonds", 1000}}},
                      {"segments",
                       {{{"end_strain", {origin_h, origin_h, origin_z}},
                         {"end_stress_MPa", {confining, confining, confining}}},
                        {{"end_strain", {0, 0, origin_z + rows.back().eps_z}},
                         {"end_stress_MPa", {confining, confining, rows.back().sigma_z}},
                         {"peak_axial_stress_MPa", peak},
                         {"peak_differential_stress_MPa", peak - confining},
                         {"E50_GPa", e50},
                         {"nu50", nu50},
                         {"peak_axial_strain", peak_strain}}}},
                      {"probes", {{"count", 0}, {"wall_seconds_mean", 0}}},
                      {"path_seconds", 1}};
  return {t, s};
}

gv::ComparisonSpec spec(const std::string& measure, const std::string& quantity,
                        std::vector<std::string> cases) {
  gv::ComparisonSpec s;
  s.id = "x";
  s.measure = measure;
  s.quantity = quantity;
  s.cases = std::move(cases);
  return s;
}

}  // namespace

TEST(CrossCaseChecks, ParsedWithTheSuite) {
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(suite_text(kRatio), "s"));
  ASSERT_EQ(suite.comparisons.size(), 1u);
  const gv::ComparisonSpec& s = suite.comparisons[0];
  EXPECT_EQ(s.measure, "ratio");
  EXPECT_EQ(s.quantity, "crack_onset_axial_strain");
  EXPECT_EQ(s.cases, (std::vector<std::string>{"t2", "t15"}));
  EXPECT_EQ(s.kind, grainwave::results::Check::Kind::at_least);
  EXPECT_EQ(s.expected, 1.0);
  // Every embedded suite still parses (the paper suite has comparisons).
  EXPECT_FALSE(gv::load_embedded_suite("paper").comparisons.empty());
}

TEST(CrossCaseChecks, BadComparisonsNameFileLineAndKey) {
  const std::string text = suite_text(kRatio);
  // The line of the comparison's `cases` key.
  int line = 1;
  for (std::size_t i = 0; i < text.find("    cases: t2"); ++i) line += text[i] == '\n';
  const std::string at = "s.yaml:" + std::to_string(line);
  EXPECT_NE(error_of(replace(text, "    detail:", "    colour: red\n    detail:")).find("colour"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "t2, t15", "t2, t99")).find("unknown case 't99'"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "t2, t15", "t2, loops")).find("kind contact-loops"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "t2, t15", "t2, t5, t15")).find("exactly 2 cases"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "measure: ratio", "measure: quotient")).find("quotient"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "crack_onset_axial_strain", "speed")).find("'speed'"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "at_least: 1", "equals: 1")).find("relative or absolute"),
            std::string::npos);
  const std::string e = error_of(replace(text, "t2, t15", "t2, t99"));
  EXPECT_NE(e.find(at), std::string::npos) << e;
  EXPECT_NE(e.find("comparisons.0.cases"), std::string::npos) << e;
  // A key the suite does not know at the top level is still rejected.
  EXPECT_NE(error_of(text + "extra: 1\n").find("extra"), std::string::npos);
}

TEST(CrossCaseChecks, RatiosAndTrendsOfCaseQuantities) {
  // Crack onset (cracks pass 1 % of 1000 bonds) at 0.004 for the first, 0.006 for the second.
  const auto a =
      triaxial(2, {{0.002, 10, -0.0005, 5, 0}, {0.004, 15, -0.001, 3, 20}}, 18, 5.0, 0.30, 0.004);
  const auto b =
      triaxial(15, {{0.004, 40, -0.0005, 8, 5}, {0.006, 60, -0.001, 4, 30}}, 62, 9.0, 0.20, 0.006);
  const auto m =
      triaxial(5, {{0.003, 20, -0.0005, 6, 0}, {0.005, 30, -0.001, 3, 15}}, 31, 6.0, 0.32, 0.005);
  std::string note;
  EXPECT_NEAR(
      gv::comparison_value(spec("ratio", "crack_onset_axial_strain", {"a", "b"}), {a, b}, note),
      0.006 / 0.004, 1e-12);
  EXPECT_NE(note.find("a = 0.004"), std::string::npos) << note;
  EXPECT_NEAR(
      gv::comparison_value(spec("difference", "peak_axial_stress_MPa", {"a", "b"}), {a, b}, note),
      62 - 18, 1e-12);
  // Peaks 18, 31, 62: smallest rise 13. E_50 5, 6, 9: smallest rise 1.
  EXPECT_DOUBLE_EQ(gv::comparison_value(spec("rising", "peak_axial_stress_MPa", {"a", "m", "b"}),
                                        {a, m, b}, note),
                   13.0);
  EXPECT_DOUBLE_EQ(
      gv::comparison_value(spec("rising", "E50_GPa", {"a", "m", "b"}), {a, m, b}, note), 1.0);
  // ν_50 0.30, 0.32, 0.20 does not fall monotonically: the smallest fall is −0.02.
  EXPECT_NEAR(gv::comparison_value(spec("falling", "nu50", {"a", "m", "b"}), {a, m, b}, note),
              -0.02, 1e-12);
}

TEST(CrossCaseChecks, RatioAtEqualStressInterpolatesTheFirstCase) {
  // Case a: Vs = 1000 + 10 σ_z on σ_z 10..40; case b: Vs = 1.1 (1000 + 10 σ_z) on σ_z 20..60.
  std::vector<Row> ra, rb;
  for (double s : {10.0, 20.0, 30.0, 40.0}) ra.push_back({s * 1e-4, s, 0, 1, 0, 1000 + 10 * s});
  for (double s : {25.0, 35.0, 45.0, 60.0})
    rb.push_back({s * 1e-4, s, 0, 1, 0, 1.1 * (1000 + 10 * s)});
  const auto a = triaxial(5, ra, 40, 1, 0.2, 0.004), b = triaxial(10, rb, 60, 1, 0.2, 0.006);
  gv::ComparisonSpec s = spec("ratio_at_equal", "", {"a", "b"});
  s.column = c::kVs;
  s.at_equal = c::kSigmaZ;
  std::string note;
  // Only σ_z = 25 and 35 lie in a's range; a is linear there, so the ratio is exactly 1.1.
  EXPECT_NEAR(gv::comparison_value(s, {a, b}, note), 1.1, 1e-12);
  EXPECT_NE(note.find("2 stages"), std::string::npos) << note;
  // No common range: not measurable.
  EXPECT_THROW(
      gv::comparison_value(
          s, {a, triaxial(10, {{0.1, 50, 0, 1, 0, 1}, {0.2, 70, 0, 1, 0, 2}}, 70, 1, 0.2, 0.2)},
          note),
      std::runtime_error);
}

TEST(CrossCaseChecks, MohrCoulombOfExactPeaks) {
  // σ_1 = 16.5 + N σ_3 with φ = 32°: the fit returns φ and c = UCS / (2 sqrt(N)) exactly.
  const double phi = 32.0 * std::numbers::pi / 180.0;
  const double n = (1 + std::sin(phi)) / (1 - std::sin(phi));
  std::vector<gv::StressPathResult> cases;
  for (double s3 : {2.0, 5.0, 15.0})
    cases.push_back(triaxial(s3, {{0.001, s3 + 5, 0, 1, 0}, {0.002, s3 + 8, 0, 1, 0}},
                             16.5 + n * s3, 1, 0.2, 0.002));
  std::string note;
  EXPECT_NEAR(gv::comparison_value(spec("mohr_coulomb_friction_angle_deg", "", {"a", "b", "c"}),
                                   cases, note),
              32.0, 1e-9);
  EXPECT_NEAR(
      gv::comparison_value(spec("mohr_coulomb_cohesion_MPa", "", {"a", "b", "c"}), cases, note),
      16.5 / (2 * std::sqrt(n)), 1e-9);
  EXPECT_NE(note.find("UCS 16.5 MPa"), std::string::npos) << note;
}

TEST(CrossCaseChecks, FjaerCalibratedOnItsOwnOutputPredictsItsOwnThirdTest) {
  // "DEM" results written by Fjær's model itself (docs/theory.md §4, parameters off the defaults):
  // a hydrostatic test with its dynamic moduli, and triaxial tests at 2 and 5 MPa to their peaks.
  // Calibrated on the first two, the model must recover the parameters and predict the third test's
  // E_static with (almost) no error.
  ga::FjaerParameters truth;
  truth.inv_p0 = 0.8e9;
  truth.p1 = 2600.0;
  truth.d = 320e3;
  // β_d stays at its default (1.5) in the calibration: the truth has it.
  const ga::DynamicModuli dynamic = ga::DynamicModuli::power_law(3e9, 2.2e9, 1e6, 0.5, 0.18);
  const ga::FjaerModel model(truth, dynamic);

  grainwave::results::StageTable h({"segment", c::kSigmaX, c::kSigmaY, c::kSigmaZ, c::kSigmaMean,
                                    c::kEpsX, c::kEpsY, c::kEpsZ, c::kKStatic, c::kEStatic,
                                    c::kNuStatic, c::kCoordination, "cracks_total", c::kEDynamic,
                                    c::kNuDynamic});
  const ga::ElasticPair d0 = dynamic(1e6, 1e6);
  h.add_row(
      {0, 1, 1, 1, 1, 0, 0, 0, kNaN, kNaN, kNaN, 5, 0, d0.youngs_modulus / 1e9, d0.poisson_ratio});
  for (const ga::FjaerSample& s : model.run(ga::FjaerPath::hydrostatic(1e6, {15e6}, 28)).samples) {
    if (s.event != ga::FjaerEvent::none) continue;
    h.add_row({0, s.sigma_x / 1e6, s.sigma_x / 1e6, s.sigma_z / 1e6, s.sigma_m / 1e6, s.eps_x,
               s.eps_x, s.eps_z, s.k_static / 1e9, kNaN, kNaN, 5, 0, s.e_dynamic / 1e9,
               s.nu_dynamic});
  }
  const gv::StressPathResult hydrostatic{h, nlohmann::json::object()};
  auto triaxial_from_model = [&](double confining) {
    const ga::TriaxialSummary t = ga::triaxial_summary(model, confining, 0.05);
    EXPECT_TRUE(t.peak_found);
    std::vector<Row> rows;
    for (const ga::FjaerSample& s :
         model.run(ga::FjaerPath::triaxial(confining, {t.peak.eps_z}, 20)).samples) {
      if (s.event != ga::FjaerEvent::none) continue;
      rows.push_back({s.eps_z, s.sigma_z / 1e6, s.eps_x, s.e_static / 1e9, 0});
    }
    return triaxial(confining / 1e6, rows, t.peak.sigma_z / 1e6, t.e50 / 1e9, t.nu50, t.peak.eps_z);
  };
  const gv::StressPathResult t2 = triaxial_from_model(2e6), t5 = triaxial_from_model(5e6);
  const gv::FjaerPrediction p = gv::predict_triaxial_with_fjaer(hydrostatic, t2, t5);
  ASSERT_TRUE(p.fit.converged) << p.fit.status;
  const std::array<double, 3> expected{truth.inv_p0, truth.p1, truth.d};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(p.fit.values[std::size_t(i)], expected[std::size_t(i)],
                0.02 * expected[std::size_t(i)])
        << i;
  EXPECT_EQ(p.axial_strain.size(), 20u);
  EXPECT_LT(p.relative_rms_error, 0.01);
  // At the model's own peak q = D γ / sqrt(σ_m) = 1 (docs/theory.md §4.2): the peak-matched D is
  // the true one, and so is its prediction.
  EXPECT_NEAR(p.peak_matched_d, truth.d, 1e-3 * truth.d);
  EXPECT_LT(p.peak_matched_relative_rms_error, 0.01);
  EXPECT_NEAR(p.peak_axial_stress_model, p.peak_axial_stress_dem, 0.01 * p.peak_axial_stress_dem);

  // A test the model does not predict is seen: a target with half the true D peaks about twice
  // as late; the calibrated model collapses (σ_z → 0) before that peak, and its
  // stages past the collapse count with E_model = 0.
  ga::FjaerParameters late = truth;
  late.d = truth.d / 2.0;
  const ga::FjaerModel late_model(late, dynamic);
  const ga::TriaxialSummary lt = ga::triaxial_summary(late_model, 5e6, 0.1);
  ASSERT_TRUE(lt.peak_found);
  std::vector<Row> rows;
  for (const ga::FjaerSample& s :
       late_model.run(ga::FjaerPath::triaxial(5e6, {lt.peak.eps_z}, 20)).samples)
    if (s.event == ga::FjaerEvent::none)
      rows.push_back({s.eps_z, s.sigma_z / 1e6, s.eps_x, s.e_static / 1e9, 0});
  const gv::FjaerPrediction off = gv::predict_triaxial_with_fjaer(
      hydrostatic, t2,
      triaxial(5, rows, lt.peak.sigma_z / 1e6, lt.e50 / 1e9, lt.nu50, lt.peak.eps_z));
  EXPECT_GT(off.stages_beyond_model, 0);
  EXPECT_EQ(off.e_static_model.back(), 0.0);
  EXPECT_GT(off.relative_rms_error, 0.2);
}

// Cross-check 5: a hydrostatic "DEM" test written by Fjær's model, made anisotropic as the DEM
// specimen is (ε_z = 0.7 ε_m, ε_h = 1.15 ε_m: the same ε_v). Fitted on it, the model recovers
// 1/P_0 and P_1 and its volumetric strain and K_static; a fit on ε_z and ε_h apart could not.
TEST(CrossCaseChecks, FjaerFittedOnAnAnisotropicHydrostaticTestRecoversItsParameters) {
  ga::FjaerParameters truth;
  truth.inv_p0 = 0.8e9;
  truth.p1 = 2600.0;
  const ga::DynamicModuli dynamic = ga::DynamicModuli::power_law(3e9, 2.2e9, 1e6, 0.5, 0.18);
  const ga::FjaerModel model(truth, dynamic);
  grainwave::results::StageTable h({"segment", c::kSigmaX, c::kSigmaY, c::kSigmaZ, c::kSigmaMean,
                                    c::kEpsX, c::kEpsY, c::kEpsZ, c::kKStatic, c::kEDynamic,
                                    c::kNuDynamic});
  const ga::ElasticPair d0 = dynamic(1e6, 1e6);
  h.add_row({0, 1, 1, 1, 1, 0, 0, 0, kNaN, d0.youngs_modulus / 1e9, d0.poisson_ratio});
  for (const ga::FjaerSample& s : model.run(ga::FjaerPath::hydrostatic(1e6, {15e6}, 14)).samples) {
    if (s.event != ga::FjaerEvent::none) continue;
    const double mean = s.eps_v / 3.0;
    h.add_row({0, s.sigma_x / 1e6, s.sigma_x / 1e6, s.sigma_z / 1e6, s.sigma_m / 1e6, 1.15 * mean,
               1.15 * mean, 0.7 * mean, s.k_static / 1e9, s.e_dynamic / 1e9, s.nu_dynamic});
  }
  const gv::FjaerHydrostaticFit f =
      gv::fit_fjaer_on_hydrostatic(gv::StressPathResult{h, nlohmann::json::object()});
  ASSERT_TRUE(f.fit.converged) << f.fit.status;
  EXPECT_NEAR(f.fit.values[0], truth.inv_p0, 0.01 * truth.inv_p0);
  EXPECT_NEAR(f.fit.values[1], truth.p1, 0.01 * truth.p1);
  EXPECT_EQ(f.sigma_m.size(), 14u);
  EXPECT_LT(f.relative_rms_error, 1e-3);
  EXPECT_LT(f.k_static_relative_rms, 0.01);
}

// A calibration start outside the model's domain (D three times the truth: the model collapses
// before the record's peak) is moved inside by lowering D; a start inside is kept.
TEST(CrossCaseChecks, FjaerStartOutsideTheDomainIsMovedInside) {
  ga::FjaerParameters truth;
  truth.inv_p0 = 0.8e9;
  truth.p1 = 2600.0;
  truth.d = 320e3;
  const ga::DynamicModuli dynamic = ga::DynamicModuli::power_law(3e9, 2.2e9, 1e6, 0.5, 0.18);
  const ga::TriaxialSummary t = ga::triaxial_summary(ga::FjaerModel(truth, dynamic), 2e6, 0.05);
  ASSERT_TRUE(t.peak_found);
  ga::FjaerRecord record;
  record.path = ga::FjaerPath{{2e6, std::nullopt}, {ga::Leg{ga::LegKind::triaxial, t.peak.eps_z}}};
  for (int i = 1; i <= 5; ++i)
    record.observations.push_back({0, t.peak.eps_z * i / 5.0, 1e6, kNaN});
  const std::vector<ga::FjaerRecord> records{record};
  EXPECT_EQ(gv::feasible_start(truth, dynamic, records).d, truth.d);
  ga::FjaerParameters strong = truth;
  strong.d = 3.0 * truth.d;
  EXPECT_THROW(ga::FjaerModel(strong, dynamic).run(record.path), std::domain_error);
  const ga::FjaerParameters moved = gv::feasible_start(strong, dynamic, records);
  EXPECT_LT(moved.d, strong.d);
  EXPECT_GE(moved.d, 0.8 * truth.d);  // the first D in the domain, not far below it
  EXPECT_NO_THROW(ga::FjaerModel(moved, dynamic).run(record.path));
}

TEST(CrossCaseChecks, EvaluatedFromTheResultsFolderAndAFailedCaseFailsIt) {
  const fs::path dir = fs::temp_directory_path() / "grainwave_cross_case_test";
  fs::remove_all(dir);
  const auto a = triaxial(2, {{0.002, 10, 0, 5, 0}, {0.004, 15, 0, 3, 20}}, 18, 5, 0.3, 0.004);
  const auto b = triaxial(15, {{0.004, 40, 0, 8, 5}, {0.006, 60, 0, 4, 30}}, 62, 9, 0.2, 0.006);
  for (const auto& [name, r] : {std::pair{"t2", &a}, std::pair{"t15", &b}}) {
    fs::create_directories(dir / name);
    r->stages.write(dir / name / "stages.csv");
    std::ofstream(dir / name / "summary.json") << r->summary.dump();
  }
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(suite_text(kRatio), "s"));
  const auto checks = gv::evaluate_comparisons(suite.comparisons, dir, {});
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_EQ(checks[0].id, "onset");
  EXPECT_EQ(checks[0].case_name, "t2, t15");
  EXPECT_NEAR(checks[0].measured, 1.5, 1e-12);
  EXPECT_TRUE(checks[0].pass());
  EXPECT_NE(checks[0].detail.find("later onset"), std::string::npos);

  const auto failed = gv::evaluate_comparisons(suite.comparisons, dir, {{"t15", "diverged"}});
  EXPECT_TRUE(std::isnan(failed[0].measured));
  EXPECT_FALSE(failed[0].pass());
  EXPECT_NE(failed[0].detail.find("t15 did not complete: diverged"), std::string::npos);

  fs::remove_all(dir / "t2");  // missing files: not measured, the reason in the detail
  const auto missing = gv::evaluate_comparisons(suite.comparisons, dir, {});
  EXPECT_TRUE(std::isnan(missing[0].measured));
  EXPECT_NE(missing[0].detail.find("not measured"), std::string::npos);
  fs::remove_all(dir);
}
