// The report's Figs 8-9 and the curves behind cross-case checks. Figs 8-9: peak axial stress, E_50
// and ν_50 of the triaxial cases against their confining stress, each beside the calibration band
// its checks give (expected ± tolerance).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/results_report.hpp"
#include "results/results_folder.hpp"
#include "tests/file_support.hpp"

namespace fs = std::filesystem;
namespace gr = grainwave::reports;

namespace {

using grainwave::testing::read_text;

void triaxial_case(const fs::path& dir, const std::string& name, double confining, double peak,
                   double e50, double nu50) {
  fs::create_directories(dir / name);
  std::ofstream(dir / name / "case.json") << R"({"kind": "stress-path", "status": "completed"})";
  std::ofstream(dir / name / "summary.json") << nlohmann::json{
      {"path", "triaxial"},
      {"segments",
       {{{"name", "hydrostatic"}},
        {{"name", "triaxial"},
         {"end_stress_MPa", {confining, confining, peak - 1}},
         {"peak_axial_stress_MPa", peak},
         {"E50_GPa", e50},
         {"nu50", nu50}}}}}.dump();
}

}  // namespace

TEST(ConfinementFigures, PointsAndBandsPerTriaxialCase) {
  const fs::path dir = fs::path(::testing::TempDir()) / "confinement_figures";
  fs::remove_all(dir);
  triaxial_case(dir, "t15", 15, 55.5, 9.5, 0.18);
  triaxial_case(dir, "t2", 2, 21.25, 5.25, 0.31);
  triaxial_case(dir, "t5", 5, 30.5, 6.75, 0.27);
  // A hydrostatic case is not a point of the figures.
  fs::create_directories(dir / "h");
  std::ofstream(dir / "h" / "case.json") << R"({"kind": "stress-path", "status": "completed"})";
  std::ofstream(dir / "h" / "summary.json") << R"({"path": "hydrostatic", "segments": [{}]})";
  grainwave::results::write_checks(
      dir / "checks.json",
      {{"peak-2", "t2", "peak_axial_stress_MPa", 21.25, 23,
        grainwave::results::Check::Kind::absolute, 2.5, "band"},
       {"peak-15", "t15", "peak_axial_stress_MPa", 55.5, 64,
        grainwave::results::Check::Kind::relative, 0.125, "band"},
       {"e50-5", "t5", "E50_GPa", 6.75, 6.5, grainwave::results::Check::Kind::absolute, 1.5,
        "band"},
       // an at_least check is a bound, not a band
       {"nu-5", "t5", "nu50", 0.27, 0.1, grainwave::results::Check::Kind::at_least, 0, "bound"}});
  const gr::ReportSummary r = gr::render_results_report(dir);
  const fs::path figures = dir / "report" / "figures";
  ASSERT_TRUE(fs::exists(figures / "confinement_peak_stress.svg"));
  ASSERT_TRUE(fs::exists(figures / "confinement_e50.svg"));
  ASSERT_TRUE(fs::exists(figures / "confinement_nu50.svg"));
  EXPECT_TRUE(fs::exists(figures / "confinement_peak_stress.gp"));
  // The bands first (drawn underneath): 23 ± 2.5 at 2 MPa, 64 ± 12.5 % at 15; then the DEM
  // points in confinement order.
  const std::string peak = read_text(figures / "confinement_peak_stress.csv");
  EXPECT_LT(peak.find("21.25"), peak.find("30.5"));
  EXPECT_LT(peak.find("30.5"), peak.find("55.5"));
  EXPECT_NE(peak.find("20.5"), std::string::npos) << peak;
  EXPECT_NE(peak.find("25.5"), std::string::npos) << peak;
  EXPECT_NE(peak.find(",56,"), std::string::npos) << peak;
  EXPECT_NE(peak.find(",15,72,"), std::string::npos) << peak;
  const std::string nu = read_text(figures / "confinement_nu50.csv");
  EXPECT_EQ(nu.find("band"), std::string::npos) << nu;  // no band from the at_least check
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("Strength and moduli vs confinement"), std::string::npos);
  EXPECT_GE(r.figures, 3);
  fs::remove_all(dir);
}

TEST(ConfinementFigures, NoneWithFewerThanTwoTriaxialCases) {
  const fs::path dir = fs::path(::testing::TempDir()) / "confinement_one";
  fs::remove_all(dir);
  triaxial_case(dir, "t5", 5, 30.5, 6.75, 0.27);
  grainwave::results::write_checks(dir / "checks.json", {});
  gr::render_results_report(dir);
  EXPECT_FALSE(fs::exists(dir / "report" / "figures" / "confinement_peak_stress.svg"));
  fs::remove_all(dir);
}

TEST(ComparisonCurves, EachCsvDrawnAgainstItsFirstColumn) {
  const fs::path dir = fs::path(::testing::TempDir()) / "comparison_curves";
  fs::remove_all(dir);
  fs::create_directories(dir / "comparisons");
  grainwave::results::write_checks(
      dir / "checks.json", {{"fjaer.predicts", "h, t2, t5", "fjaer_prediction_error", 0.1, 0.25,
                             grainwave::results::Check::Kind::at_most, 0, "predicts"}});
  grainwave::results::StageTable t({"eps_z_deviatoric", "E_static_DEM_GPa", "E_static_Fjaer_GPa"});
  t.add_row({0.001, 5.0, 5.5});
  t.add_row({0.002, 3.0, 3.25});
  t.write(dir / "comparisons" / "fjaer.predicts.csv");
  gr::render_results_report(dir);
  const fs::path figures = dir / "report" / "figures";
  ASSERT_TRUE(fs::exists(figures / "comparison_fjaer.predicts.svg"));
  const std::string csv = read_text(figures / "comparison_fjaer.predicts.csv");
  EXPECT_NE(csv.find("3.25"), std::string::npos) << csv;
  EXPECT_NE(read_text(dir / "report" / "report.md").find("Check fjaer.predicts"),
            std::string::npos);
  fs::remove_all(dir);
}

// Each case's section says what its static moduli were fitted on (summary.json's numerics).
TEST(ConfinementFigures, CaseSectionsNameTheStrainMeasure) {
  const fs::path dir = fs::path(::testing::TempDir()) / "strain_measure_sentence";
  fs::remove_all(dir);
  for (const char* name : {"gauge", "plates"}) {
    fs::create_directories(dir / name);
    std::ofstream(dir / name / "case.json") << R"({"kind": "stress-path", "status": "completed"})";
  }
  std::ofstream(dir / "gauge" / "summary.json") << nlohmann::json{
      {"path", "hydrostatic"},
      {"numerics",
       {{"strain_measure", "interior"},
        {"gauge_margin_mm", 1.9977},
        {"gauge_elements", 1687}}}}.dump();
  std::ofstream(dir / "plates" / "summary.json") << nlohmann::json{
      {"path", "hydrostatic"},
      {"numerics", {{"strain_measure", "plates"}}}}.dump();
  gr::render_results_report(dir);
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("interior strain gauge: 1687 elements at least 2.00 mm inside every plate"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Static moduli on the plates' strain."), std::string::npos) << md;
  fs::remove_all(dir);
}
