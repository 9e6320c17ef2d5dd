// The paper's observations added for issue 20 (verification/observations.hpp), on synthetic
// stage tables whose answers follow by construction; and the unloading's gap to the elastic
// control (verification/elastic_control.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/nan.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/cross_case_checks.hpp"
#include "verification/elastic_control.hpp"
#include "verification/observations.hpp"

namespace gv = grainwave::verification;
namespace c = grainwave::results::columns;
namespace fs = std::filesystem;

namespace {

using grainwave::kNaN;

const std::vector<std::string> kColumns{
    "segment",     c::kSigmaX,           c::kSigmaY,       c::kSigmaZ,     c::kEpsZ,
    c::kKStatic,   c::kKDynamic,         c::kEStatic,      c::kEDynamic,   c::kNuStatic,
    c::kNuDynamic, c::kNuStaticUniaxial, c::kCoordination, "cracks_total", c::kPlasticIndicator,
    c::kVp,        "Vp_x_m_s",           "Vp_y_m_s"};

struct Row {
  double segment, sx, sz, ez, ks, kd, es, ed, nus, nud, nuu, z, cracks, pz, vp, vpx;
};

grainwave::results::StageTable table(const std::vector<Row>& rows) {
  grainwave::results::StageTable t(kColumns);
  for (const Row& r : rows)
    t.add_row({r.segment, r.sx, r.sx, r.sz, r.ez, r.ks, r.kd, r.es, r.ed, r.nus, r.nud, r.nuu, r.z,
               r.cracks, r.pz, r.vp, r.vpx, r.vpx});
  return t;
}

nlohmann::json summary(int segments, double origin, double peak) {
  nlohmann::json s = {{"specimen", {{"bonds", 1000}}}, {"segments", nlohmann::json::array()}};
  for (int k = 0; k < segments; ++k) s["segments"].push_back({{"end_strain", {0, 0, origin}}});
  if (std::isfinite(peak)) s["segments"].back()["peak_axial_strain"] = peak;
  return s;
}

// A hydrostatic loading: K_s/K_d 0.5 → 0.4 while K_d − K_s grows 1 → 3; ε_c,pz 1e-5 → 2e-4.
grainwave::results::StageTable hydrostatic() {
  std::vector<Row> rows;
  const double ks[3] = {1.0, 1.5, 2.0}, kd[3] = {2.0, 3.5, 5.0}, pz[3] = {1e-5, 1e-4, 2e-4};
  for (int i = 0; i < 3; ++i)
    rows.push_back({0, 1.0 + i, 1.0 + i, 0.001 * (i + 1), ks[i], kd[i], kNaN, kNaN, kNaN, 0.2, kNaN,
                    5.0, 0, pz[i], kNaN, kNaN});
  return table(rows);
}

// A triaxial test: approach to ε_z = 0.001 (segment 0), then the deviatoric loading with the
// peak 0.004 into it (ε_z = 0.005). Bonds 1000: the onset (10 broken in the segment) at ε_z 0.004.
grainwave::results::StageTable triaxial() {
  struct T {
    double ez, sz, es, ed, nus, nud, z, cracks, pz, vp, vpx;
  };
  std::vector<Row> rows{
      {0, 2, 2, 0.001, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, 5.5, 0, 1e-4, kNaN, kNaN}};
  for (const T& r : {T{0.002, 10, 6.0, 8.0, 0.20, 0.25, 5.5, 0, 2e-4, 2000, 1900},
                     T{0.003, 18, 6.4, kNaN, 0.21, kNaN, 5.5, 2, 3e-4, kNaN, kNaN},
                     T{0.004, 22, 2.9, 7.5, 0.30, 0.28, 5.3, 12, 5e-4, 2200, 2000},
                     T{0.005, 23, 1.0, kNaN, 0.50, kNaN, 5.0, 40, 8e-4, kNaN, kNaN},
                     T{0.006, 21, -1.0, 6.0, 0.65, 0.60, 4.8, 90, 1e-3, 2300, 1800},
                     T{0.007, 20, 0.5, 5.0, 0.80, 0.40, 4.6, 150, 1.2e-3, 2250, 1500}})
    rows.push_back({1, 2, r.sz, r.ez, kNaN, kNaN, r.es, r.ed, r.nus, r.nud, kNaN, r.z, r.cracks,
                    r.pz, r.vp, r.vpx});
  return table(rows);
}

}  // namespace

TEST(Observations, HydrostaticTrendsAndPlasticityFromTheStart) {
  const gv::Measurements m = gv::observation_measurements(hydrostatic(), summary(1, 0.003, kNaN));
  EXPECT_DOUBLE_EQ(m.at("k_ratio_trend"), 0.4 / 0.5);  // ¶80's falling ratio
  EXPECT_DOUBLE_EQ(m.at("k_gap_growth"), 3.0);         // ¶67
  EXPECT_DOUBLE_EQ(m.at("plastic_at_first_stage"), 1e-5 / 2e-4);
  EXPECT_TRUE(std::isnan(m.at("nu_static_over_dynamic_max")));  // no cracks, no onset
}

TEST(Observations, ChangesOfTheModuliAgainstTheCrackOnset) {
  const gv::Measurements m = gv::observation_measurements(triaxial(), summary(2, 0.001, 0.004));
  // E_static's maximum 6.4 at 0.003; half of it first at 0.004 (2.9): at the onset.
  EXPECT_DOUBLE_EQ(m.at("e_static_drop_strain"), 0.004);
  EXPECT_DOUBLE_EQ(m.at("e_static_drop_after_onset"), 0.0);
  // ν_static to the peak (ε_z ≤ 0.005): 0.20, 0.21, 0.30, 0.50; the chord 0.20 → 0.50 lies 0.09
  // above at 0.003 and 0.10 above at 0.004: the knee is at the onset.
  EXPECT_NEAR(m.at("nu_static_rise"), 0.30, 1e-12);
  EXPECT_DOUBLE_EQ(m.at("nu_static_rise_strain"), 0.004);
  EXPECT_DOUBLE_EQ(m.at("nu_static_rise_after_onset"), 0.0);
  // From the onset on, the admissible ν_s/ν_d: 0.30/0.28 and 0.80/0.40 (ν_d = 0.60 at 0.006 is
  // no elastic wave, left out).
  EXPECT_DOUBLE_EQ(m.at("nu_static_over_dynamic_max"), 2.0);
  EXPECT_DOUBLE_EQ(m.at("coordination_change_after_onset"), 4.6 - 5.3);
  EXPECT_DOUBLE_EQ(m.at("plastic_growth_after_onset"), 1.2e-3 / 5e-4);
  // Vp anisotropy up to the peak (probed 0.002 and 0.004): 2000/1900 and 2200/2000.
  EXPECT_DOUBLE_EQ(m.at("vp_axial_over_lateral"), 1.1);
}

TEST(Observations, UniaxialPoissonRatioAroundTheOnsetAndThePathSlope) {
  std::vector<Row> rows{
      {0, 5, 5, 0.001, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, 5.5, 0, 1e-4, kNaN, kNaN}};
  const double nuu[4] = {0.20, 0.20, 0.18, 0.17}, cracks[4] = {0, 2, 15, 40};
  for (int i = 0; i < 4; ++i)
    rows.push_back({1, 5.0 + 2.0 * (i + 1), 5.0 + 10.0 * (i + 1), 0.002 + 0.001 * i, kNaN, kNaN,
                    kNaN, kNaN, kNaN, kNaN, nuu[i], 5.5, cracks[i], 2e-4, kNaN, kNaN});
  const gv::Measurements m = gv::observation_measurements(table(rows), summary(2, 0.001, kNaN));
  EXPECT_NEAR(m.at("nu_uniaxial_after_over_before_onset"), 0.175 / 0.20, 1e-12);  // ¶76
  EXPECT_NEAR(m.at("sigma_h_slope_early"), 0.2, 1e-12);
}

TEST(Observations, ReloadingBelowTheEarlierMaximum) {
  // Load (ratio 0.6 at the last virgin stage), unload (0.9), reload below the maximum (0.66, 0.78),
  // then past it (0.6, not counted).
  std::vector<Row> rows;
  const double ez[6] = {0.001, 0.002, 0.0015, 0.0017, 0.0019, 0.0025};
  const double ratio[6] = {0.7, 0.6, 0.9, 0.66, 0.78, 0.6};
  for (int i = 0; i < 6; ++i)
    rows.push_back({double(i < 2   ? 0
                           : i < 3 ? 1
                                   : 2),
                    1, 1, ez[i], ratio[i], 1.0, kNaN, kNaN, kNaN, 0.2, kNaN, 5.0, 0, 1e-4, kNaN,
                    kNaN});
  const gv::Measurements m = gv::observation_measurements(table(rows), summary(3, 0.001, kNaN));
  EXPECT_NEAR(m.at("reload_stiffening"), 0.72 / 0.6, 1e-12);
}

TEST(Observations, UnloadingClosesTheGapToTheElasticControl) {
  // Case: virgin ratio 0.6, unloading 0.8 and 0.9; the control (elastic) 0.9 throughout.
  grainwave::results::StageTable case_stages(
      {c::kStage, "segment", c::kSigmaMean, c::kEpsZ, c::kKStatic, c::kKDynamic});
  grainwave::results::StageTable control(
      {c::kStage, "segment", c::kSigmaMean, c::kEpsZ, c::kKStatic, c::kKDynamic});
  const double ez[4] = {0.001, 0.002, 0.0018, 0.0016}, ks[4] = {0.7, 0.6, 0.8, 0.9};
  for (int i = 0; i < 4; ++i) {
    case_stages.add_row({double(i), i < 2 ? 0.0 : 1.0, 1.0, ez[i], ks[i], 1.0});
    control.add_row({double(i), i < 2 ? 0.0 : 1.0, 1.0, ez[i], 0.9, 1.0});
  }
  // (mean 0.85 − 0.6)/(0.9 − 0.6).
  EXPECT_NEAR(gv::unloading_gap_closed(case_stages, control), 5.0 / 6.0, 1e-12);
  // The control unloads at other stage numbers (a cycle at a strain, stages at stresses): its own
  // unloading stages count, wherever they are.
  grainwave::results::StageTable shifted(
      {c::kStage, "segment", c::kSigmaMean, c::kEpsZ, c::kKStatic, c::kKDynamic});
  const double ez_control[5] = {0.001, 0.0015, 0.002, 0.0019, 0.0017};
  for (int i = 0; i < 5; ++i)
    shifted.add_row({double(i), i < 3 ? 0.0 : 1.0, 1.0, ez_control[i], i < 3 ? 0.95 : 0.9, 1.0});
  EXPECT_NEAR(gv::unloading_gap_closed(case_stages, shifted), 5.0 / 6.0, 1e-12);
}

TEST(Observations, StrainLocalisationInTheSlices) {
  const fs::path dir = fs::temp_directory_path() / "grainwave_slices";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::vector<double>& ev) {
    std::ofstream out(dir / name);
    out << "x_m,z_m,eps_v,count\n";
    for (std::size_t i = 0; i < ev.size(); ++i) out << i << ",0," << ev[i] << ",10\n";
  };
  // Ten cells each. First slice: deviations ±1 everywhere (share of the top tenth 1/10); last:
  // one cell carries 9 of the 18 units of |ε_v − mean| (mean 0: +9, then −1 × 9).
  write("strain_slice_0_hydrostatic.csv", {1, -1, 1, -1, 1, -1, 1, -1, 1, -1});
  write("strain_slice_1_uniaxial-strain.csv", {9, -1, -1, -1, -1, -1, -1, -1, -1, -1});
  const gv::Measurements m = gv::slice_measurements(dir);
  EXPECT_NEAR(m.at("slice_localisation"), 9.0 / 18.0, 1e-12);
  EXPECT_NEAR(m.at("slice_localisation_growth"), 5.0, 1e-12);
  fs::remove_all(dir);
  EXPECT_TRUE(std::isnan(gv::slice_measurements(dir).at("slice_localisation")));
}

// ¶78 as one number: how much more the higher initial stress raises Vs than Vp at equal σ_z.
TEST(Observations, VpAgainstVsSensitivityToTheInitialStress) {
  auto result = [](double vp_factor, double vs_factor) {
    grainwave::results::StageTable t({"segment", c::kSigmaZ, c::kVp, c::kVs, c::kNuDynamic});
    for (double s : {10.0, 20.0, 30.0, 40.0})
      t.add_row({1, s, vp_factor * (1000 + 10 * s), vs_factor * (500 + 5 * s), 0.2});
    return gv::StressPathResult{t, summary(2, 0.001, kNaN)};
  };
  gv::ComparisonSpec spec;
  spec.measure = "ratio_at_equal";
  spec.column = c::kVp;
  spec.relative_to = c::kVs;
  spec.at_equal = c::kSigmaZ;
  std::string note;
  const double v = gv::comparison_value(spec, {result(1.0, 1.0), result(1.02, 1.10)}, note);
  EXPECT_NEAR(v, 0.02 / 0.10, 1e-9);
  EXPECT_NE(note.find("Vs_m_s ratio 1.1"), std::string::npos) << note;
}
