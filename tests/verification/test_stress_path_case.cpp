// The stress-path case kind: a DEM case inline in a suite, run through parse_suite / run_suite,
// measured on its stages.csv (the paper's observations of §5.1–5.2 as quantities), specimens
// cached in the suite folder, and a bad key inside the inline case refused with file, line and
// key before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "results/results_folder.hpp"
#include "verification/suite.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

// A small triaxial test past the peak with probes at every second stage.
const char* kSuite = R"(suite: stress-path-test
cases:
  - name: small-triaxial
    kind: stress-path
    case:
      name: small-triaxial
      specimen: {count: 200, porosity: 0.46, seed: 1, genesis: {unbalanced_force_ratio: 0.02}}
      path: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.2 /s,
             until_strain: 0.012}
      stages: {every_strain: 0.001}
      numerics: {scaled_timestep: 1 us, moduli_strain_window: 0.0005, strain_measure: plates}
      probes: {every: 2, axes: z, traces: false}
    checks:
      - {id: t.cracks, category: software, quantity: cracks_total, at_least: 1, detail: bonds break}
      - {id: t.peak, category: software, quantity: peak_axial_stress_MPa, at_least: 5, detail: above confinement}
)";

}  // namespace

TEST(StressPathCase, SmallTriaxialRunsMeasuresAndCachesItsSpecimen) {
  const fs::path out = fs::temp_directory_path() / "grainwave-test-stress-path-case";
  fs::remove_all(out);
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(kSuite, "s.yaml"));
  const gv::SuiteResult r = gv::run_suite(suite, gv::SuiteOptions{out, 1, false, false});
  ASSERT_EQ(r.cases.size(), 1u);
  ASSERT_TRUE(r.cases[0].completed) << r.cases[0].error;
  const gv::Measurements& m = r.cases[0].measurements;
  // The triaxial quantities exist and are physical.
  EXPECT_GT(m.at("peak_axial_stress_MPa"), 5.0);
  EXPECT_GT(m.at("peak_differential_stress_MPa"), 0.0);
  EXPECT_NEAR(m.at("peak_axial_stress_MPa") - 5.0, m.at("peak_differential_stress_MPa"), 0.2);
  EXPECT_GT(m.at("E50_GPa"), 0.0);
  EXPECT_GT(m.at("cracks_total"), 0.0);
  EXPECT_EQ(m.at("cracks_total"),
            m.at("cracks_tensile") + m.at("cracks_compressive") + m.at("cracks_shear"));
  EXPECT_GT(m.at("bonds"), m.at("cracks_total"));
  // Their values on 200 elements are chaotic (a one-ulp change moves the peak by a stage): that
  // they are measured, and at most their maxima. The values: test_stress_path_measurements.cpp.
  EXPECT_TRUE(std::isfinite(m.at("e_static_at_peak_over_max")));
  EXPECT_LE(m.at("e_static_at_peak_over_max"), 1.0);
  EXPECT_TRUE(std::isfinite(m.at("e_dynamic_at_peak_over_max")));
  EXPECT_LE(m.at("e_dynamic_at_peak_over_max"), 1.0);
  // Picks on 200 elements are rough (the slabs are a few elements): only that they exist.
  EXPECT_GT(m.at("vp_first"), 0.0);
  EXPECT_GT(m.at("vs_first"), 0.0);
  EXPECT_GT(m.at("probe_seconds_mean"), 0.0);
  EXPECT_GT(m.at("crack_onset_axial_strain"), 0.0);
  EXPECT_TRUE(std::isnan(m.at("inv_p_r_squared")) || m.at("inv_p_r_squared") <= 1.0);
  ASSERT_EQ(r.checks.size(), 2u);
  for (const grainwave::results::Check& c : r.checks)
    EXPECT_TRUE(c.pass()) << c.id << ": " << c.measured;
  EXPECT_TRUE(fs::exists(out / "small-triaxial" / "stages.csv"));
  EXPECT_TRUE(fs::exists(out / "small-triaxial" / "cracks.vtu"));
  EXPECT_FALSE(fs::is_empty(out / "specimens"));
  // The suite's warm-up made the specimen (with every core), so the case read it from the cache.
  std::ifstream summary_file(out / "small-triaxial" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_TRUE(summary["specimen"]["from_cache"].get<bool>());
  fs::remove_all(out);
}

TEST(StressPathCase, BadKeyInTheInlineCaseNamesFileLineAndKey) {
  std::string text = kSuite;
  const std::string from = "porosity: 0.46,";
  text.replace(text.find(from), from.size(), "porosity: 0.46, colour: red,");
  try {
    gv::parse_suite(gv::ConfigSection::load_string(text, "s.yaml"));
    FAIL() << "no error";
  } catch (const gv::ConfigError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "cases.0.case.specimen.colour");
  }
}
