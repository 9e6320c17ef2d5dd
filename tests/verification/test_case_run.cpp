// `grainwave run` end to end on a small specimen: cached genesis, stages.csv with the static
// moduli (eq 14), summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"

using namespace grainwave::verification;
using namespace grainwave::results;

namespace {

const char* kHydrostatic = R"(name: small-hydrostatic
specimen:
  count: 120
  porosity: 0.485
  seed: 11
  genesis: {friction: 0.5, tune_friction: true, unbalanced_force_ratio: 0.02, floater_iterations: 0}
path:
  type: hydrostatic
  stress: 4 MPa
  stress_rate: 400 MPa/s
stages:
  every_stress: 0.5 MPa
numerics:
  scaled_timestep: 1 us
  moduli_strain_window: 0.0004
  strain_measure: plates
)";

// A fresh (emptied) folder `name` under the system's temporary folder.
std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

// One-thread run options that cache specimens in `dir` and write to its `out` subfolder.
RunOptions one_thread_options(const std::filesystem::path& dir, const std::string& out) {
  RunOptions options;
  options.out = dir / out;
  options.cache = dir / "cache";
  options.threads = 1;
  return options;
}

}  // namespace

TEST(CaseRun, HydrostaticCaseWritesStagesWithBulkModulusAndCachesTheSpecimen) {
  const auto dir = fresh_dir("grainwave-test-case-run");
  const CaseSpec spec = read_case(ConfigSection::load_string(kHydrostatic, "small.yaml"));
  RunOptions options = one_thread_options(dir, "out");
  const nlohmann::json first = run_case(spec, options);
  EXPECT_FALSE(first["specimen"]["from_cache"].get<bool>());
  EXPECT_NEAR(first["specimen"]["porosity"].get<double>(), 0.485, 0.01);

  const StageTable table = StageTable::read(options.out / "stages.csv");
  ASSERT_GE(table.rows(), 8u);
  const auto sigma_m = table.column(columns::kSigmaMean);
  const auto k = table.column(columns::kKStatic);
  const auto internal = table.column(columns::kSigmaZInternal);
  const auto cracks = table.column("cracks_total");
  EXPECT_NEAR(sigma_m.back(), 4.0, 0.05);
  // Eq (14) from the local fit: finite and positive once loaded; the Love–Weber stress follows
  // the plates.
  int finite = 0;
  for (std::size_t i = 1; i < table.rows(); ++i) {
    if (std::isfinite(k[i])) {
      EXPECT_GT(k[i], 0.0) << i;
      ++finite;
    }
  }
  EXPECT_GE(finite, 5);
  EXPECT_NEAR(internal.back(), table.column(columns::kSigmaZ).back(), 0.15 * 4.0);
  EXPECT_EQ(cracks.back(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(options.out / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(options.out / "record.csv"));
  // Fig 16's slice of the segment: hydrostatic compression shows as a positive local ε_v whose
  // mean over the slice is the order of the plates' ε_v.
  const auto slice_file = options.out / "strain_slice_0_hydrostatic.csv";
  ASSERT_TRUE(std::filesystem::exists(slice_file));
  EXPECT_TRUE(std::filesystem::exists(options.out / "strain_slice_0_hydrostatic.vtu"));
  std::ifstream slice(slice_file);
  std::string line;
  std::getline(slice, line);
  ASSERT_EQ(line.rfind("x_m,z_m,eps_v,", 0), 0u) << line;
  int cells = 0, finite_cells = 0;
  double sum = 0.0;
  while (std::getline(slice, line)) {
    ++cells;
    std::stringstream fields(line);
    std::string x, z, ev;
    std::getline(fields, x, ',');
    std::getline(fields, z, ',');
    std::getline(fields, ev, ',');
    if (ev == "nan") continue;
    ++finite_cells;
    sum += std::stod(ev);
  }
  EXPECT_EQ(cells, 20 * 40);
  ASSERT_GT(finite_cells, 0);
  const double plates_eps_v = table.column(columns::kEpsV).back();
  EXPECT_GT(sum / finite_cells, 0.3 * plates_eps_v);
  EXPECT_LT(sum / finite_cells, 1.5 * plates_eps_v);

  // Second run: the specimen comes from the cache, the results are identical.
  options.out = dir / "again";
  const nlohmann::json second = run_case(spec, options);
  EXPECT_TRUE(second["specimen"]["from_cache"].get<bool>());
  const StageTable again = StageTable::read(options.out / "stages.csv");
  EXPECT_EQ(again.column(columns::kSigmaZ), table.column(columns::kSigmaZ));
  std::filesystem::remove_all(dir);
}

// Probes at stages (issue 7): Vp, Vs and the dynamic moduli (eqs 15, 19, 20, 23, 24) per stage
// and per picker in stages.csv, traces in traces/, and the loading path bitwise the same as
// without probes (a probe restores its snapshot).
TEST(CaseRun, ProbesAtStagesAddDynamicColumnsAndLeaveThePathUnchanged) {
  const auto dir = fresh_dir("grainwave-test-case-run-probes");
  // 300 elements: the smallest specimen whose transducer slabs (two diameters thick, a quarter
  // of the length from the plates) hold enough elements for stable picks.
  const std::string plain_text = R"(name: probed-hydrostatic
specimen: {count: 300, porosity: 0.46, seed: 11, genesis: {unbalanced_force_ratio: 0.02}}
path: {type: hydrostatic, stress: 4 MPa, stress_rate: 1000 MPa/s}
stages: {every_stress: 0.5 MPa}
numerics: {scaled_timestep: 1 us, strain_measure: plates}
)";
  const std::string probed_text = plain_text + "probes: {every: 2, axes: z}\n";
  const CaseSpec plain = read_case(ConfigSection::load_string(plain_text, "plain.yaml"));
  const CaseSpec probed = read_case(ConfigSection::load_string(probed_text, "probed.yaml"));
  ASSERT_EQ(probed.probe_every, 2);
  RunOptions options = one_thread_options(dir, "plain");
  run_case(plain, options);
  options.out = dir / "probed";
  const nlohmann::json summary = run_case(probed, options);

  const StageTable a = StageTable::read(dir / "plain" / "stages.csv");
  const StageTable b = StageTable::read(dir / "probed" / "stages.csv");
  EXPECT_EQ(a.column(columns::kSigmaZ), b.column(columns::kSigmaZ));
  EXPECT_EQ(a.column(columns::kEpsV), b.column(columns::kEpsV));
  EXPECT_FALSE(a.has_column(columns::kVp));

  const auto vp = b.column(columns::kVp), vs = b.column(columns::kVs);
  const auto kd = b.column(columns::kKDynamic), ks = b.column(columns::kKStatic);
  const auto inv_p = b.column(columns::kInverseP);
  ASSERT_TRUE(b.has_column(columns::velocity_by_picker(columns::kVp, "cross-correlation")));
  int probed_stages = 0;
  double first_vp = 0.0, last_vp = 0.0;
  for (std::size_t i = 0; i < b.rows(); ++i) {
    if (!std::isfinite(vp[i])) continue;
    ++probed_stages;
    EXPECT_GT(vp[i], vs[i]) << i;
    EXPECT_GT(vs[i], 0.0) << i;
    if (std::isfinite(ks[i])) {
      // Paper §5.1: the static bulk modulus is below the dynamic one at every stage; eq (24).
      EXPECT_LT(ks[i], kd[i]) << i;
      EXPECT_NEAR(inv_p[i], 3.0 / (1.0 / ks[i] - 1.0 / kd[i]), 1e-9 * inv_p[i]) << i;
    }
    if (first_vp == 0.0) first_vp = vp[i];
    last_vp = vp[i];
  }
  EXPECT_GE(probed_stages, 4);
  EXPECT_EQ(summary["probes"]["count"].get<int>(), probed_stages);
  EXPECT_GT(last_vp, first_vp);  // stiffer under stress
  EXPECT_TRUE(std::filesystem::exists(dir / "probed" / "traces" / "stage000_P_zz.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "probed" / "traces" / "stage000_S_zx.csv"));
  std::filesystem::remove_all(dir);
}

// numerics.strain_measure: interior (the default) fits the static moduli on the interior strain
// gauge (lab/strain_gauge.hpp) and keeps the plates' strains beside it; a specimen with no
// interior is refused naming file, line, key and the allowed values.
TEST(CaseRun, InteriorStrainGaugeFeedsTheModuliAndTheWallLayersShowInThePlates) {
  const auto dir = fresh_dir("grainwave-test-case-run-gauge");
  RunOptions options = one_thread_options(dir, "none");
  std::string no_interior = kHydrostatic;
  no_interior.erase(no_interior.find("  strain_measure: plates\n"));
  try {
    run_case(read_case(ConfigSection::load_string(no_interior, "small.yaml")), options);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "numerics.strain_measure");
    EXPECT_EQ(e.file(), "small.yaml");
    const std::string what = e.what();
    EXPECT_NE(what.find("at least 50"), std::string::npos) << what;
    EXPECT_NE(what.find("allowed: interior, plates"), std::string::npos) << what;
  }

  // 600 elements, a gauge one diameter inside the plates.
  const CaseSpec spec = read_case(ConfigSection::load_string(R"(name: gauge
specimen: {count: 600, porosity: 0.46, seed: 5, genesis: {unbalanced_force_ratio: 0.02}}
path: {type: hydrostatic, stress: 4 MPa, stress_rate: 1000 MPa/s}
stages: {every_stress: 1 MPa}
numerics: {scaled_timestep: 1 us, gauge_margin_diameters: 1}
)",
                                                             "gauge.yaml"));
  options.out = dir / "gauge";
  const nlohmann::json summary = run_case(spec, options);
  EXPECT_EQ(summary["numerics"]["strain_measure"], "interior");
  EXPECT_GE(summary["numerics"]["gauge_elements"].get<int>(), 50);
  const StageTable t = StageTable::read(options.out / "stages.csv");
  const StageTable record = StageTable::read(options.out / "record.csv");
  EXPECT_EQ(t.column(columns::kEpsZ), t.column(columns::kEpsZInterior));
  EXPECT_EQ(record.column(columns::kEpsX), record.column(columns::kEpsXInterior));
  const std::size_t last = t.rows() - 1;
  const double interior = t.column(columns::kEpsV)[last];
  const double plates = t.column(columns::kEpsXPlates)[last] +
                        t.column(columns::kEpsYPlates)[last] + t.column(columns::kEpsZPlates)[last];
  EXPECT_GT(interior, 0.0);
  // The default platens are stiff (case_file.hpp stiff_platen): what is left between the two
  // measures is the looser layer along the plates, within the 20 % the suites check.
  EXPECT_NEAR(plates / interior, 1.0, 0.2);
  const auto k = t.column(columns::kKStatic);
  EXPECT_TRUE(std::isfinite(k[last]) && k[last] > 0.0);

  // Hertz–Mindlin plates at the grains' E are softer than the grain contacts: their compliance
  // is in the plates' strain only.
  CaseSpec soft = spec;
  soft.wall_law = grainwave::dem::LawChoice<grainwave::dem::HertzMindlinLaw>{};
  options.out = dir / "soft";
  run_case(soft, options);
  const StageTable s = StageTable::read(options.out / "stages.csv");
  const double soft_plates = s.column(columns::kEpsXPlates)[last] +
                             s.column(columns::kEpsYPlates)[last] +
                             s.column(columns::kEpsZPlates)[last];
  EXPECT_GT(soft_plates, 1.2 * s.column(columns::kEpsV)[last]);
  std::filesystem::remove_all(dir);
}

// The relaxed elastic tangent (lab/elastic_stiffness.hpp) at every probed stage of a specimen with
// an interior beyond its clamped layer: the columns are there, finite and consistent with C.
TEST(CaseRun, ProbedStagesCarryTheRelaxedElasticTangent) {
  const auto dir = fresh_dir("grainwave-test-case-run-tangent");
  RunOptions options = one_thread_options(dir, "run");
  const CaseSpec spec = read_case(ConfigSection::load_string(R"(name: tangent
specimen: {count: 1500, porosity: 0.40, seed: 3, bonds: false}
law: {name: hertz-mindlin, youngs_modulus: 90.2 GPa, poisson_ratio: 0.1, friction_coefficient: 0.3}
path: {type: hydrostatic, stress: 4 MPa, stress_rate: 1000 MPa/s}
stages: {every_stress: 2 MPa}
numerics: {scaled_timestep: 1 us}
probes: {every: 1, axes: z, p_frequency: 300 kHz, s_frequency: 200 kHz}
)",
                                                             "tangent.yaml"));
  run_case(spec, options);
  const StageTable t = StageTable::read(options.out / "stages.csv");
  ASSERT_TRUE(t.has_column(columns::kKElastic));
  auto c = [&](int i, int j) { return t.column(columns::stiffness_component(i, j)); };
  const auto k = t.column(columns::kKElastic), m = t.column(columns::kMElastic),
             g = t.column(columns::kGElastic), nu = t.column(columns::kNuElastic),
             asym = t.column(columns::kElasticAsymmetry);
  int measured = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!std::isfinite(k[i])) continue;
    ++measured;
    const double normal_block =
        c(0, 0)[i] + c(1, 1)[i] + c(2, 2)[i] + 2.0 * (c(0, 1)[i] + c(0, 2)[i] + c(1, 2)[i]);
    // K = Σ C_ij (i, j ≤ 3) / 9 sums both triangles; the columns hold the upper one, so the two
    // differ by at most the measured asymmetry ‖C − Cᵀ‖/‖C‖ times ‖C‖ (< 3 M here).
    EXPECT_NEAR(k[i], normal_block / 9.0, asym[i] * 3.0 * m[i]) << i;
    EXPECT_DOUBLE_EQ(m[i], c(2, 2)[i]) << i;                               // z is the probed axis
    EXPECT_NEAR(g[i], 0.5 * (c(3, 3)[i] + c(4, 4)[i]), 1e-9 * g[i]) << i;  // yz, xz
    EXPECT_GT(k[i], 0.0) << i;
    EXPECT_GT(m[i], k[i]) << i;
    EXPECT_GT(nu[i], 0.0) << i;
    EXPECT_LT(nu[i], 0.5) << i;
    EXPECT_LT(asym[i], 0.05) << i;  // a relaxed elastic network's stiffness is symmetric
  }
  EXPECT_GE(measured, 2);  // the stages at 2 and 4 MPa (the start, at the locked-in 0.1 MPa, may
                           // have no relaxed state to measure)
  std::filesystem::remove_all(dir);
}

// A specimen too small for the interior gauge: the refusal says whether the interior strain was
// the file's choice or the default, and how to choose the plates (issue 25: it named a key the
// file did not have without saying so).
TEST(CaseRun, NoInteriorIsRefusedSayingWhetherInteriorWasTheDefault) {
  const auto dir = fresh_dir("grainwave-test-case-run-no-interior");
  const std::string small =
      "name: small\nspecimen: {count: 200, seed: 3}\n"
      "path: {type: hydrostatic, stress: 2 MPa, stress_rate: 1000 MPa/s}\n";
  for (const bool given : {false, true}) {
    const CaseSpec spec = read_case(ConfigSection::load_string(
        small + (given ? "numerics: {strain_measure: interior}\n" : ""), "small.yaml"));
    try {
      run_case(spec, one_thread_options(dir, given ? "given" : "default"));
      ADD_FAILURE() << "ran without an interior";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "numerics.strain_measure");
      const std::string what = e.what();
      EXPECT_EQ(what.find("interior is the default") != std::string::npos, !given) << what;
      EXPECT_NE(what.find("(allowed: interior, plates)"), std::string::npos) << what;
    }
  }
}
