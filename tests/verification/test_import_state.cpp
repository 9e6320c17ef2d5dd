// Imported packings keep their state (issue: imports that keep their state): the plates start on
// the file's box and carry its overlaps from step 0, a packing in equilibrium there stays there,
// and a stress path starts from the stresses it carries, not from zero.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "results/results_folder.hpp"
#include "tests/file_support.hpp"
#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"
#include "verification/sphere_file.hpp"

using namespace grainwave::verification;
using namespace grainwave::results;

namespace {

const std::string kPacking = std::string(GRAINWAVE_TEST_DATA_DIR) + "/hm-equilibrium-1000.txt";

// The shipped packing's laws: frictionless Hertz–Mindlin grains and plates (its .yaml).
const char* kLaws = R"(law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2,
      friction_coefficient: 0, restitution: 0.5}
wall_law: {name: hertz-mindlin, youngs_modulus: 10 GPa, poisson_ratio: 0.2,
           friction_coefficient: 0, restitution: 0.5}
numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
           strain_measure: plates}
strain_slice: {nx: 0}
)";

CaseSpec import_case(const std::string& path_yaml) {
  const std::string text =
      "name: imported\nspecimen: {source: import, file: " + kPacking + "}\n" + kLaws + path_yaml;
  return read_case(ConfigSection::load_string(text, "imported.yaml"));
}

// The plate stresses the file's overlaps give statically: F = (4/3) E* sqrt(r) δ^{3/2} per
// sphere pressing into a plate (R* = r against a flat), over the plate's area.
std::array<double, 3> static_plate_stress(const SphereSet& s) {
  const double e_star = 10e9 / (2.0 * (1.0 - 0.2 * 0.2));
  std::array<double, 3> stress{};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const double area = (s.box.hi[b] - s.box.lo[b]) * (s.box.hi[c] - s.box.lo[c]);
    double force = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double x = a == 0 ? s.x[i] : a == 1 ? s.y[i] : s.z[i];
      for (double gap : {x - s.box.lo[a], s.box.hi[a] - x}) {
        const double overlap = s.r[i] - gap;
        if (overlap > 0.0) force += 4.0 / 3.0 * e_star * std::sqrt(s.r[i]) * std::pow(overlap, 1.5);
      }
    }
    stress[a] = 0.5 * force / area;  // mean of the two plates
  }
  return stress;
}

StageTable run_imported(const CaseSpec& spec, const std::string& folder) {
  RunOptions options;
  options.out = grainwave::testing::empty_temp_dir(folder);
  options.cache = options.out / "cache";
  options.threads = 1;
  run_case(spec, options);
  return StageTable::read(options.out / "record.csv");
}

}  // namespace

TEST(ImportState, DefaultsAreUnbondedOnTheBoxWithAStartStage) {
  const CaseSpec spec = import_case(
      "path: {type: general, segments: [{x: hold, y: hold, z: hold, until_steps: 1000}]}\n");
  EXPECT_FALSE(spec.bond_pairs);
  EXPECT_EQ(spec.platens, grainwave::lab::PlatenPlacement::box);
  EXPECT_TRUE(spec.stages.at_start);
  EXPECT_EQ(spec.segments[0].until_steps, 1000);
}

TEST(ImportState, BondsOnLoadedPlatensAreRefusedNamingTheKey) {
  const std::string text = "name: x\nspecimen: {source: import, file: " + kPacking +
                           ", bonds: true, platens: box}\npath: {type: hydrostatic, stress: 1 "
                           "MPa, stress_rate: 100 MPa/s}\n";
  try {
    read_case(ConfigSection::load_string(text, "x.yaml"));
    FAIL() << "accepted bonds on loaded platens";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "specimen.platens");
    EXPECT_NE(std::string(e.what()).find("allowed: touching, box"), std::string::npos);
  }
}

// Done when: over its first 1 000 steps with the platens still, the plate stresses of a packing
// in equilibrium at its box stay within 1 % of the static value its overlaps give.
TEST(ImportState, PackingInEquilibriumStaysThereWithPlatensStill) {
  const std::array<double, 3> expected = static_plate_stress(read_sphere_file(kPacking));
  const StageTable record = run_imported(
      import_case("path: {type: general, segments: [{name: still, x: hold, y: hold, z: hold, "
                  "until_steps: 1000}]}\n"),
      "grainwave-test-import-still");
  const char* columns[3] = {"sigma_x_MPa", "sigma_y_MPa", "sigma_z_MPa"};
  for (int a = 0; a < 3; ++a) {
    ASSERT_GT(expected[a], 0.5e6);
    const auto& sigma = record.column(columns[a]);
    ASSERT_GT(sigma.size(), 40u);
    // Step 0: the overlaps' force exactly (the file's small velocities add a dashpot part).
    EXPECT_NEAR(sigma.front() * 1e6, expected[a], 1e-6 * expected[a]) << columns[a];
    for (double s : sigma) EXPECT_NEAR(s * 1e6, expected[a], 0.01 * expected[a]) << columns[a];
  }
  EXPECT_GE(record.column("step").back(), 1000.0);
}

// A stress path on the imported state ramps from its 0.8 MPa, never unloading towards zero.
TEST(ImportState, HydrostaticPathStartsFromTheImportedStress) {
  const StageTable record = run_imported(
      import_case("path: {type: hydrostatic, stress: 1.2 MPa, stress_rate: 200 MPa/s}\n"),
      "grainwave-test-import-ramp");
  std::vector<double> sigma;
  for (std::size_t i = 0; i < record.rows(); ++i)
    sigma.push_back((record.column("sigma_x_MPa")[i] + record.column("sigma_y_MPa")[i] +
                     record.column("sigma_z_MPa")[i]) /
                    3.0);
  double lowest = sigma.front();
  for (double s : sigma) lowest = std::min(lowest, s);
  EXPECT_GT(sigma.front(), 0.78);
  EXPECT_GT(lowest, 0.99 * sigma.front());
  EXPECT_NEAR(sigma.back(), 1.2, 0.01 * 1.2);
}

// A probe frequency the specimen cannot resolve (a wavelength below two grains even at the
// grains' own P speed) is refused before the case runs, naming the key (issue 25).
TEST(ImportState, ProbeFrequencyBeyondTheSpecimensBandIsRefusedNamingTheKey) {
  const CaseSpec spec = import_case(
      "path: {type: general, segments: [{x: hold, y: hold, z: hold, until_steps: "
      "100}]}\nprobes: {every: 1, p_frequency: 40 MHz}\n");
  try {
    run_imported(spec, "grainwave-test-import-frequency");
    FAIL() << "a 40 MHz probe ran";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "probes.p_frequency");
    EXPECT_NE(std::string(e.what()).find("below two mean grain diameters"), std::string::npos)
        << e.what();
  }
}
