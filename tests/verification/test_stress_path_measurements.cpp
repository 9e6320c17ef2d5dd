// The stress-path kind's measurements (verification/stress_path_case.hpp) on a synthetic
// stages table whose answers are known by construction: the paper's observations of §5.1–5.2
// as numbers (K_static vs K_dynamic, 1/P linearity, V–σ exponents, E and ν static vs dynamic at
// the peak, crack onset) and of §5.3 and the cycles (uniaxial-strain ν, the σ_h–σ_z bend-over,
// static moduli on unloading).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/nan.hpp"
#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/stress_path_case.hpp"

namespace gv = grainwave::verification;
namespace c = grainwave::results::columns;

namespace {

using grainwave::kNaN;

// Segment 0: hydrostatic at σ_m = 1, 2, 3 MPa; segment 1: triaxial, peak 0.004 into the segment
// (which starts at ε_z = 0.003), probes at every other stage.
grainwave::results::StageTable synthetic() {
  grainwave::results::StageTable t({"segment", c::kSigmaMean, c::kEpsZ, c::kKStatic, c::kEStatic,
                                    c::kNuStatic, c::kCoordination, "cracks_total", c::kKDynamic,
                                    c::kEDynamic, c::kNuDynamic, c::kVp, c::kVs, c::kInverseP});
  for (double s : {1.0, 2.0, 3.0}) {
    const double ks = 0.8 + 0.2 * s, kd = s < 3.0 ? 2.5 + 0.5 * s : 1.3;  // the last: K_d < K_s
    t.add_row({0, s, 0.001 * s, ks, kNaN, kNaN, 4.9 + 0.1 * s, 0, kd, kNaN, kNaN,
               1000.0 * std::pow(s, 0.25), 600.0 * std::pow(s, 1.0 / 6.0), 2.0 + 0.5 * s});
  }
  struct Row {
    double ez, es, nus, ed, nud, cracks;
  };
  for (const Row& r :
       {Row{0.004, 4.0, 0.20, 8.0, 0.25, 0}, Row{0.005, 3.0, 0.25, kNaN, kNaN, 0},
        Row{0.006, 2.0, 0.30, 7.0, 0.28, 5}, Row{0.007, 0.4, 0.50, kNaN, kNaN, 12},
        Row{0.0075, 0.1, 0.60, 6.0, 0.30, 30}, Row{0.008, -1.0, 0.70, kNaN, kNaN, 50}})
    t.add_row(
        {1, 10.0, r.ez, kNaN, r.es, r.nus, 5.3, r.cracks, kNaN, r.ed, r.nud, kNaN, kNaN, kNaN});
  return t;
}

nlohmann::json summary() {
  return nlohmann::json::parse(R"({
    "cracks_total": 50, "cracks_by_mode": {"tensile": 30, "compressive": 5, "shear": 15},
    "specimen": {"bonds": 1000},
    "segments": [{"end_strain": [0, 0, 0.003]},
                 {"end_strain": [0, 0, 0.008], "peak_axial_stress_MPa": 26.7,
                  "peak_differential_stress_MPa": 21.7, "E50_GPa": 4.0, "nu50": 0.15,
                  "peak_axial_strain": 0.004}],
    "probes": {"count": 6, "wall_seconds_mean": 1.5}, "path_seconds": 100})");
}

}  // namespace

TEST(StressPathMeasurements, HydrostaticObservations) {
  const gv::Measurements m = gv::stress_path_measurements(synthetic(), summary());
  EXPECT_DOUBLE_EQ(m.at("k_static_below_dynamic_fraction"), 2.0 / 3.0);
  EXPECT_NEAR(m.at("inv_p_r_squared"), 1.0, 1e-12);  // 1/P = 2 + 0.5 σ_m exactly
  EXPECT_NEAR(m.at("inv_p_slope"), 0.5, 1e-12);
  EXPECT_NEAR(m.at("vp_stress_exponent"), 0.25, 1e-12);
  EXPECT_NEAR(m.at("vs_stress_exponent"), 1.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.at("vp_first"), 1000.0);
  EXPECT_DOUBLE_EQ(m.at("vp_last"), 1000.0 * std::pow(3.0, 0.25));
  EXPECT_NEAR(m.at("coordination_change"), 5.3 - 5.0, 1e-12);
  EXPECT_EQ(m.at("cracks_total"), 50.0);
  EXPECT_EQ(m.at("cracks_shear"), 15.0);
  EXPECT_EQ(m.at("bonds"), 1000.0);
  EXPECT_EQ(m.at("probe_seconds_mean"), 1.5);
}

TEST(StressPathMeasurements, TriaxialObservationsAtThePeak) {
  const gv::Measurements m = gv::stress_path_measurements(synthetic(), summary());
  // The peak is at ε_z = 0.003 + 0.004: E_static there over its largest value (0.4 / 4).
  EXPECT_DOUBLE_EQ(m.at("e_static_at_peak_over_max"), 0.1);
  // The probed stage nearest the peak is ε_z = 0.0075: E_dyn 6 over its largest 8.
  EXPECT_DOUBLE_EQ(m.at("e_dynamic_at_peak_over_max"), 0.75);
  // ν and the E gap at the nearest stage with all four (0.0075) and the first such (0.004).
  EXPECT_DOUBLE_EQ(m.at("nu_static_over_dynamic_at_peak"), 0.6 / 0.3);
  EXPECT_DOUBLE_EQ(m.at("nu_static_over_dynamic_start"), 0.2 / 0.25);
  EXPECT_DOUBLE_EQ(m.at("e_gap_growth"), (6.0 - 0.1) / (8.0 - 4.0));
  // Cracks pass 1 % of the bonds (10) at ε_z = 0.007, 0.004 into the segment.
  EXPECT_NEAR(m.at("crack_onset_axial_strain"), 0.004, 1e-15);
  EXPECT_DOUBLE_EQ(m.at("crack_onset_axial_strain_total"), 0.007);  // from the path's start
  EXPECT_EQ(m.at("peak_axial_stress_MPa"), 26.7);
  EXPECT_EQ(m.at("E50_GPa"), 4.0);
}

TEST(StressPathMeasurements, WithoutProbesTheDynamicQuantitiesAreNaN) {
  grainwave::results::StageTable t({"segment", c::kSigmaMean, c::kEpsZ, c::kKStatic, c::kEStatic,
                                    c::kNuStatic, c::kCoordination, "cracks_total"});
  t.add_row({0, 1.0, 0.001, 1.0, kNaN, kNaN, 5.0, 0});
  t.add_row({0, 2.0, 0.002, 1.2, kNaN, kNaN, 5.1, 0});
  nlohmann::json s = summary();
  s["segments"] = nlohmann::json::array({s["segments"][0]});
  s["probes"]["count"] = 0;
  const gv::Measurements m = gv::stress_path_measurements(t, s);
  EXPECT_TRUE(std::isnan(m.at("k_static_below_dynamic_fraction")));
  EXPECT_TRUE(std::isnan(m.at("vp_first")));
  EXPECT_TRUE(std::isnan(m.at("inv_p_r_squared")));
  EXPECT_TRUE(std::isnan(m.at("e_dynamic_at_peak_over_max")));
  EXPECT_TRUE(std::isnan(m.at("peak_axial_stress_MPa")));  // no deviatoric segment
  EXPECT_TRUE(std::isnan(m.at("probe_seconds_mean")));
}

TEST(StressPathMeasurements, UniaxialStrainPoissonRatiosAndTheBendOver) {
  // Compaction stages (segment 1): σ_h rises at 0.5 per MPa of σ_z over the first three stages
  // and at 0.25 over the last three (the middle one is in both halves): the path bends over,
  // late/early = 0.5. ν_static (eq 21) is below ν_dynamic at two of the three probed stages.
  grainwave::results::StageTable t({"segment", c::kSigmaX, c::kSigmaY, c::kSigmaZ, c::kSigmaMean,
                                    c::kEpsZ, c::kKStatic, c::kEStatic, c::kNuStatic,
                                    c::kNuStaticUniaxial, c::kNuDynamic, c::kCoordination,
                                    "cracks_total"});
  t.add_row({0, 10, 10, 10, 10, 0.003, 1, kNaN, kNaN, kNaN, kNaN, 5, 0});
  struct R {
    double sz, sh, nus, nud;
  };
  for (const R& r : {R{10, 10, 0.30, 0.25}, R{12, 11, kNaN, kNaN}, R{14, 12, 0.20, 0.25},
                     R{16, 12.5, kNaN, 0.25}, R{18, 13, 0.15, 0.26}})
    t.add_row({1, r.sh, r.sh, r.sz, (r.sz + 2 * r.sh) / 3, 0.003 + r.sz * 1e-4, kNaN, kNaN, kNaN,
               r.nus, r.nud, 5, 0});
  const gv::Measurements m = gv::stress_path_measurements(t, summary());
  EXPECT_DOUBLE_EQ(m.at("nu_uniaxial_static_below_dynamic_fraction"), 2.0 / 3.0);
  EXPECT_NEAR(m.at("sigma_h_slope_late_over_early"), 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(m.at("unloading_stiffening")));  // no unloading stage
}

TEST(StressPathMeasurements, UnloadingStiffeningOnAHydrostaticAndATriaxialCycle) {
  // Hydrostatic cycle (K pairs): virgin ratios 0.4, 0.5, 0.6, unloading 0.9 and 0.96, reloading
  // 0.95 (below the previous ε_z maximum: not virgin), virgin again 0.65. Stiffening =
  // mean(0.9, 0.96) / 0.6 (the last virgin stage before the unloading).
  grainwave::results::StageTable h({"segment", c::kSigmaMean, c::kEpsZ, c::kKStatic, c::kKDynamic,
                                    c::kEStatic, c::kNuStatic, c::kCoordination, "cracks_total"});
  struct R {
    double segment, ez, ratio;
  };
  for (const R& r : {R{0, 0.001, 0.4}, R{0, 0.002, 0.5}, R{0, 0.003, 0.6}, R{1, 0.0025, 0.9},
                     R{1, 0.002, 0.96}, R{2, 0.0025, 0.95}, R{2, 0.0035, 0.65}})
    h.add_row({r.segment, 1000 * r.ez, r.ez, 2 * r.ratio, 2, kNaN, kNaN, 5, 0});
  nlohmann::json s = summary();
  s["segments"] = nlohmann::json::array({{{"end_strain", {0, 0, 0.003}}},
                                         {{"end_strain", {0, 0, 0.002}}},
                                         {{"end_strain", {0, 0, 0.0035}}}});
  EXPECT_NEAR(gv::stress_path_measurements(h, s).at("unloading_stiffening"),
              0.5 * (0.9 + 0.96) / 0.6, 1e-12);

  // Triaxial cycle inside one segment (E pairs; the stage without a probe is skipped):
  // virgin 0.5 then 0.45 (last before unloading), unloading 0.9, reload, virgin.
  grainwave::results::StageTable t({"segment", c::kSigmaMean, c::kEpsZ, c::kKStatic, c::kEStatic,
                                    c::kEDynamic, c::kNuStatic, c::kCoordination, "cracks_total"});
  for (const R& r : {R{1, 0.001, 0.5}, R{1, 0.002, 0.45}, R{1, 0.003, kNaN}, R{1, 0.0022, 0.9},
                     R{1, 0.0031, 0.4}})
    t.add_row({r.segment, 10, r.ez, kNaN, 4 * r.ratio, 4, 0.2, 5, 0});
  EXPECT_NEAR(gv::stress_path_measurements(t, summary()).at("unloading_stiffening"), 0.9 / 0.45,
              1e-12);
}

TEST(StressPathMeasurements, ProbesWithInadmissiblePoissonRatiosAreLeftOut) {
  // A failed pick after the peak (Vs > Vp: ν_dynamic = 2, E_dynamic = 100 GPa) would make the
  // largest E_dynamic 100 and the peak's ratio 0.06; left out, the answers of the synthetic
  // table stand and the rejection is counted.
  grainwave::results::StageTable t = synthetic();
  t.add_row({1, 10.0, 0.0085, kNaN, -1.5, 0.8, 5.3, 50, 3.0, 100.0, 2.0, 900.0, 1200.0, kNaN});
  const gv::Measurements m = gv::stress_path_measurements(t, summary());
  EXPECT_DOUBLE_EQ(m.at("e_dynamic_at_peak_over_max"), 0.75);
  EXPECT_DOUBLE_EQ(m.at("dynamic_stages_rejected"), 1.0);
  EXPECT_DOUBLE_EQ(
      gv::stress_path_measurements(synthetic(), summary()).at("dynamic_stages_rejected"), 0.0);
  EXPECT_TRUE(gv::admissible_dynamic(0.3));
  EXPECT_TRUE(gv::admissible_dynamic(kNaN));  // not probed
  EXPECT_FALSE(gv::admissible_dynamic(0.5));
  EXPECT_FALSE(gv::admissible_dynamic(-0.1));
}
