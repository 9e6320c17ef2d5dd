// `grainwave verify --resume` through run_suite: a suite whose stress-path case was stopped after
// a stage (SuiteOptions::stop_after_stage) reports the case as not completed and keeps its
// checkpoint; run again with resume, the case continues from the next stage (said on the
// terminal) and its stages.csv, record.csv and measurements are those of an uninterrupted suite
// run (wall times aside). A third run with resume takes the completed case as it is.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "results/results_folder.hpp"
#include "results/stage_columns.hpp"
#include "verification/case_runner.hpp"
#include "verification/suite.hpp"

namespace gv = grainwave::verification;
namespace fs = std::filesystem;

namespace {

const char* kSuite = R"(suite: resume-test
cases:
  - name: small
    kind: stress-path
    case:
      name: small
      specimen: {count: 200, porosity: 0.46, seed: 1, genesis: {unbalanced_force_ratio: 0.02}}
      path: {type: triaxial, stress: 2 MPa, stress_rate: 1000 MPa/s, strain_rate: 0.4 /s,
             until_strain: 0.003}
      stages: {every_strain: 0.001}
      numerics: {scaled_timestep: 1 us, moduli_strain_window: 0.0005, strain_measure: plates}
      probes: {every: 1, from_segment: 1, axes: z, traces: false}
    checks:
      - {id: s.peak, category: software, quantity: peak_axial_stress_MPa, at_least: 2, detail: above confinement}
)";

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

gv::SuiteOptions suite_options(const fs::path& out, bool resume, int stop_after_stage = -1) {
  gv::SuiteOptions o{out, 1, resume, false};
  o.stop_after_stage = stop_after_stage;
  return o;
}

}  // namespace

TEST(SuiteResume, StoppedCaseContinuesFromItsCheckpointAndMatchesTheWholeRun) {
  const fs::path root = fs::temp_directory_path() / "grainwave-test-suite-resume";
  fs::remove_all(root);
  const gv::Suite suite = gv::parse_suite(gv::ConfigSection::load_string(kSuite, "s.yaml"));
  const gv::SuiteResult whole = gv::run_suite(suite, suite_options(root / "whole", false));
  ASSERT_TRUE(whole.cases[0].completed) << whole.cases[0].error;
  const grainwave::results::StageTable stages =
      grainwave::results::StageTable::read(root / "whole" / "small" / "stages.csv");
  const int stop = 2;
  ASSERT_GT(int(stages.rows()), stop + 2);

  const fs::path parts = root / "parts";
  const gv::SuiteResult stopped = gv::run_suite(suite, suite_options(parts, false, stop));
  EXPECT_FALSE(stopped.cases[0].completed);
  EXPECT_NE(stopped.cases[0].error.find("stopped after stage 2"), std::string::npos)
      << stopped.cases[0].error;
  EXPECT_FALSE(stopped.all_passed());
  EXPECT_TRUE(fs::exists(gv::checkpoint_file(parts / "small")));
  std::ifstream record(parts / "small" / "case.json");
  EXPECT_EQ(nlohmann::json::parse(record)["status"], "interrupted");

  ::testing::internal::CaptureStderr();
  const gv::SuiteResult resumed = gv::run_suite(suite, suite_options(parts, true));
  const std::string terminal = ::testing::internal::GetCapturedStderr();
  ASSERT_TRUE(resumed.cases[0].completed) << resumed.cases[0].error;
  EXPECT_FALSE(resumed.cases[0].resumed);  // it ran (continued), it was not taken as it was
  EXPECT_NE(terminal.find("[small] resumed at stage 3 of case small"), std::string::npos)
      << terminal;
  EXPECT_FALSE(fs::exists(gv::checkpoint_file(parts / "small")));
  EXPECT_TRUE(resumed.all_passed());

  EXPECT_EQ(file_text(root / "whole" / "small" / "record.csv"),
            file_text(parts / "small" / "record.csv"));
  const grainwave::results::StageTable again =
      grainwave::results::StageTable::read(parts / "small" / "stages.csv");
  ASSERT_EQ(again.rows(), stages.rows());
  ASSERT_EQ(again.columns(), stages.columns());
  for (const std::string& name : stages.columns()) {
    if (grainwave::results::columns::is_wall_time(name)) continue;
    const auto a = stages.column(name), b = again.column(name);
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_TRUE(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))) << name << " " << i;
  }
  for (const auto& [quantity, value] : whole.cases[0].measurements) {
    if (quantity == "path_seconds" || quantity == "probe_seconds_mean") continue;
    const double other = resumed.cases[0].measurements.at(quantity);
    EXPECT_TRUE(value == other || (std::isnan(value) && std::isnan(other))) << quantity;
  }

  // Completed now: a further resume takes the case from its case.json.
  const gv::SuiteResult third = gv::run_suite(suite, suite_options(parts, true));
  EXPECT_TRUE(third.cases[0].completed);
  EXPECT_TRUE(third.cases[0].resumed);
  fs::remove_all(root);
}
