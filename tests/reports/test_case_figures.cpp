// The figures of one case (reports/case_figures.hpp): chosen by the path type, measurements as
// markers over dashed references, the marks a reader checks a curve against, inadmissible picks
// as flagged points, colour-blind-safe colours, human axis labels.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "reports/results_report.hpp"
#include "results/column_dictionary.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "results/trace_header.hpp"
#include "tests/file_support.hpp"

namespace fs = std::filesystem;
namespace gr = grainwave::reports;
namespace col = grainwave::results::columns;
using grainwave::testing::read_text;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A stress-path case folder: stages.csv with the columns every path writes, summary.json naming
// the path type (and whether the last segment reached its peak).
void write_case(const fs::path& dir, const std::string& path_type, bool peak_reached) {
  grainwave::results::StageTable t({col::kStage,       col::kSigmaZ,        col::kSigmaX,
                                    col::kSigmaMean,   col::kEpsX,          col::kEpsZ,
                                    col::kEpsV,        col::kKStatic,       col::kKDynamic,
                                    col::kEStatic,     col::kEDynamic,      col::kNuStatic,
                                    col::kNuDynamic,   col::kCracksTensile, col::kCracksCompressive,
                                    col::kCracksShear, col::kCoordination,  col::kVp,
                                    col::kVs,          col::kInverseP});
  for (int i = 0; i < 6; ++i) {
    const double s = 1.0 + i;
    const double peak_shape = path_type == "triaxial" ? 10.0 - (i - 4) * (i - 4) : 2.0 * s;
    t.add_row({double(i),
               peak_shape,
               s,
               s,
               -1e-4 * i,
               1e-3 * i,
               2e-3 * i,
               2.0 + 0.2 * s,
               3.0 + 0.2 * s,
               4.0 - 0.1 * i,
               6.0,
               0.2,
               0.25,
               0.0,
               0.0,
               0.0,
               5.0 + 0.01 * i,
               1400.0 + 70 * s,
               900.0 + 45 * s,
               10.0 + 2.0 * s + 0.01 * i * i});
  }
  t.write(dir / "stages.csv");
  std::ofstream(dir / "summary.json")
      << R"({"path": ")" << path_type
      << R"(", "probes": {"reference_picker": "first-peak"}, "segments": [{"peak_reached": )"
      << (peak_reached ? "true" : "false") << "}]}";
}

// The least a case folder has (a report takes a folder with a stages.csv for a case).
void write_stage_numbers(const fs::path& dir) {
  grainwave::results::StageTable t({col::kStage});
  t.add_row({0.0});
  t.write(dir / "stages.csv");
}

bool has_figure(const fs::path& dir, const std::string& name) {
  return fs::exists(dir / "report" / "figures" / (name + ".svg"));
}

std::string script(const fs::path& dir, const std::string& name) {
  return read_text(dir / "report" / "figures" / (name + ".gp"));
}

}  // namespace

TEST(CaseFigures, HydrostaticCaseGetsNoDeviatoricFiguresAndNoEmptyCrackPlot) {
  const fs::path dir = fresh("figures_hydrostatic");
  write_case(dir / "hydro", "hydrostatic", false);
  (void)gr::render_results_report(dir);
  for (const char* f : {"hydro_bulk_moduli", "hydro_velocities", "hydro_inverse_p"})
    EXPECT_TRUE(has_figure(dir, f)) << f;
  for (const char* f : {"hydro_young_moduli", "hydro_poisson_ratios", "hydro_cracks",
                        "hydro_stress_lateral", "hydro_stress_path"})
    EXPECT_FALSE(has_figure(dir, f)) << f;
  EXPECT_NE(read_text(dir / "report" / "report.md").find("No bond broke on this path"),
            std::string::npos);
}

TEST(CaseFigures, TriaxialCaseMarksItsPeakOnlyWhenReached) {
  const fs::path reached = fresh("figures_peak");
  write_case(reached / "tri", "triaxial", true);
  (void)gr::render_results_report(reached);
  EXPECT_TRUE(has_figure(reached, "tri_young_moduli"));
  EXPECT_FALSE(has_figure(reached, "tri_bulk_moduli"));
  const std::string gp = script(reached, "tri_stress_strain");
  EXPECT_NE(gp.find("with points pt 9 ps 2 title 'peak 10 MPa'"), std::string::npos) << gp;

  const fs::path rising = fresh("figures_no_peak");
  write_case(rising / "tri", "triaxial", false);
  (void)gr::render_results_report(rising);
  EXPECT_EQ(script(rising, "tri_stress_strain").find("'peak "), std::string::npos);
}

TEST(CaseFigures, HumanAxisLabelsColourBlindColoursAndAFittedLine) {
  const fs::path dir = fresh("figures_labels");
  write_case(dir / "hydro", "hydrostatic", false);
  (void)gr::render_results_report(dir);
  const std::string gp = script(dir, "hydro_velocities");
  const std::string label = grainwave::results::axis_label(col::kSigmaMean);
  EXPECT_NE(label, col::kSigmaMean);
  EXPECT_NE(gp.find("set xlabel '" + label + "'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set linetype 1 lc rgb '#0072B2'"), std::string::npos) << gp;
  // Few points: markers joined by a line.
  EXPECT_NE(gp.find("with linespoints pt 7 ps 0.6 title"), std::string::npos) << gp;
  const std::string inverse_p = script(dir, "hydro_inverse_p");
  EXPECT_NE(inverse_p.find("with lines lw 2 dt 2 title 'least-squares line (R² = "),
            std::string::npos)
      << inverse_p;
}

TEST(CaseFigures, ReferencesAreDashedLinesUnderTheMeasuredMarkers) {
  const fs::path dir = fresh("figures_reference");
  grainwave::results::StageTable loop({"u_n_um", "F_n_N", "F_n_reference_N"});
  for (int i = 0; i < 100; ++i) loop.add_row({0.01 * i, 2.0 * i, 2.0 * i});
  loop.write(dir / "loops" / "loop1.csv");
  write_stage_numbers(dir / "loops");
  (void)gr::render_results_report(dir);
  const std::string gp = script(dir, "loops_loop1_normal_force");
  const auto reference = gp.find("with lines lw 2 dt 2 title 'F_n_reference_N'");
  const auto measured = gp.find("with linespoints pt 7 ps 0.6 pi 4 title 'F_n_N'");
  ASSERT_NE(reference, std::string::npos) << gp;
  ASSERT_NE(measured, std::string::npos) << gp;
  EXPECT_LT(reference, measured);  // drawn first, underneath
}

TEST(CaseFigures, LogLogVelocitiesCarryTheHertzAndPowerTwoSlopes) {
  const fs::path dir = fresh("figures_slopes");
  grainwave::results::StageTable t({"log10_sigma_m_MPa", "log10_Vp_m_s", "log10_Vp_exact_m_s"});
  for (int i = 0; i < 5; ++i) t.add_row({0.25 * i, 3.0 + 0.25 * i / 6.0, 3.0 + 0.25 * i / 6.0});
  t.write(dir / "fcc" / "scaling.csv");
  write_stage_numbers(dir / "fcc");
  (void)gr::render_results_report(dir);
  const std::string gp = script(dir, "fcc_scaling_lattice_log_velocities");
  EXPECT_NE(gp.find("with lines lw 1.5 dt 3 lc rgb '#000000' title 'slope 1/6 (Hertz)'"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("title 'slope 1/4 (power 2)'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set xlabel 'log10 mean stress σ_m (MPa)'"), std::string::npos) << gp;
  const std::string csv =
      read_text(dir / "report" / "figures" / "fcc_scaling_lattice_log_velocities.csv");
  // Both lines start on the first DEM point (0, 3) and rise n over the one decade.
  EXPECT_NE(csv.find(",0,3,0,3\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",1,3.1666666666666665,1,3.25\n"), std::string::npos) << csv;
}

TEST(CaseFigures, InadmissiblePicksAreFlaggedPointsNotPartOfTheCurve) {
  const fs::path dir = fresh("figures_flagged");
  write_case(dir / "hydro", "hydrostatic", false);
  std::ofstream(dir / "hydro" / col::kPicksFile)
      << "stage,pulse,picker,velocity_m_s,travel_time_s,quality,admissible,reason\n"
         "2,P_zz,first-peak,5000,1e-6,0,0,above_grain_speed\n"
         "2,P_zz,threshold,1500,1e-5,0.9,1,ok\n"
         "3,S_zx,first-peak,,,0,0,no_pick\n";
  (void)gr::render_results_report(dir);
  const std::string gp = script(dir, "hydro_velocities");
  // 5000 m/s is far above the admissible curve (1470-1820 m/s): counted, off the curve's scale.
  EXPECT_NE(gp.find("with points pt 6 ps 1.3 title 'Vp inadmissible (first-peak), 1 off scale'"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("set yrange [857.5:1907.5]"), std::string::npos) << gp;  // 945-1820, ± 10 %
  EXPECT_EQ(gp.find("Vs inadmissible"), std::string::npos) << "no velocity: nothing to draw";
  const std::string csv = read_text(dir / "report" / "figures" / "hydro_velocities.csv");
  EXPECT_NE(csv.find(",3,5000"), std::string::npos) << csv;  // at stage 2's sigma_m = 3 MPa
}

TEST(CaseFigures, StrainSliceUsesASequentialColourBlindPalette) {
  const fs::path dir = fresh("figures_palette");
  grainwave::results::StageTable slice({"x_m", "z_m", col::kEpsV});
  for (int i = 0; i < 9; ++i) slice.add_row({1e-3 * (i % 3), 1e-3 * (i / 3), 1e-3 * i});
  slice.write(dir / "tri" / "strain_slice_0_hydrostatic.csv");
  write_stage_numbers(dir / "tri");
  (void)gr::render_results_report(dir);
  const std::string gp = script(dir, "tri_strain_slice_0_hydrostatic");
  EXPECT_NE(gp.find("set palette defined (0 '#440154'"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("rgb 33,13,10"), std::string::npos) << "no rainbow";
}

TEST(CaseFigures, TracesMarkEachPickersArrival) {
  const fs::path dir = fresh("figures_trace_picks");
  grainwave::results::StageTable trace({"time_s", "source_m_s", "receiver_m_s"});
  const double dt = 1e-7, f = 5e5;
  for (int k = 0; k < 400; ++k) {
    const double t = k * dt;
    auto pulse = [&](double t0) {
      const double u = t - t0;
      return u > 0 && u < 1 / f ? std::sin(2 * M_PI * f * u) : 0.0;
    };
    trace.add_row({t, 0.01 * pulse(0.0), 1e-4 * pulse(1e-5)});
  }
  // The header as the probe writes it (verification/dynamic_probe.cpp): the first peak of the
  // receiver's sine at 10 us + a quarter period, admissible; a threshold pick judged not.
  namespace h = grainwave::results::trace_header;
  const std::string header = "# " + h::arrival("first-peak") + ": 1.05e-05 s\n# " +
                             h::admissible("first-peak") + ": 1\n# " + h::arrival("threshold") +
                             ": 9.8e-06 s\n# " + h::admissible("threshold") + ": 0\n";
  const fs::path file = dir / "tri" / "traces" / "stage000_P_zz.csv";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << header << trace.to_csv();
  trace.write(dir / "tri" / "traces" / "stage001_P_zz.csv");  // no arrivals recorded
  grainwave::results::StageTable stages({col::kStage, col::kSigmaMean});
  stages.add_row({0.0, 1.0});
  stages.write(dir / "tri" / "stages.csv");
  (void)gr::render_results_report(dir);
  const std::string gp = script(dir, "tri_trace_stage000_P_zz");
  EXPECT_NE(gp.find("title 'first-peak pick'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("title 'threshold pick (inadmissible)'"), std::string::npos) << gp;
  const std::string csv = read_text(dir / "report" / "figures" / "tri_trace_stage000_P_zz.csv");
  EXPECT_NE(csv.find(",10.5"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",9.7"), std::string::npos) << csv;  // 9.8 us, as printed
  const std::string plain = script(dir, "tri_trace_stage001_P_zz");
  EXPECT_EQ(plain.find(" pick'"), std::string::npos)
      << "nothing recorded, nothing marked: " << plain;
  EXPECT_EQ(plain.find("(inadmissible)"), std::string::npos) << plain;
}

// The relaxed elastic tangent is a reference the wave moduli are read against: dashed, under
// the measured markers, though its legend is the symbol and not the column name.
TEST(CaseFigures, TheElasticTangentIsDrawnAsAReference) {
  const fs::path dir = fresh("figures_elastic");
  grainwave::results::StageTable t(
      {col::kStage, col::kSigmaMean, col::kKStatic, col::kKDynamic, col::kKElastic});
  for (int i = 0; i < 4; ++i) t.add_row({double(i), 1.0 + i, 2.0 + i, 3.0 + i, 3.1 + i});
  t.write(dir / "hydro" / "stages.csv");
  (void)gr::render_results_report(dir);
  const std::string gp = script(dir, "hydro_elastic_reference_bulk");
  const grainwave::results::ColumnInfo* elastic =
      grainwave::results::describe_stage_column(col::kKElastic);
  ASSERT_NE(elastic, nullptr);
  EXPECT_NE(gp.find("with lines lw 2 dt 2 title '" + elastic->symbol + "'"), std::string::npos)
      << gp;
}
