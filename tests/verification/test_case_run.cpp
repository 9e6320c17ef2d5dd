// `grainwave run` end to end on a small specimen: cached genesis, stages.csv with the static
// moduli (eq 14), summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"
#include "verification/results.hpp"
#include "verification/stage_columns.hpp"

using namespace grainwave::verification;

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
)";

}  // namespace

TEST(CaseRun, HydrostaticCaseWritesStagesWithBulkModulusAndCachesTheSpecimen) {
  const auto dir = std::filesystem::temp_directory_path() / "grainwave-test-case-run";
  std::filesystem::remove_all(dir);
  const CaseSpec spec = read_case(ConfigSection::load_string(kHydrostatic, "small.yaml"));
  RunOptions options;
  options.out = dir / "out";
  options.cache = dir / "cache";
  options.threads = 1;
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

  // Second run: the specimen comes from the cache, the results are identical.
  options.out = dir / "again";
  const nlohmann::json second = run_case(spec, options);
  EXPECT_TRUE(second["specimen"]["from_cache"].get<bool>());
  const StageTable again = StageTable::read(options.out / "stages.csv");
  EXPECT_EQ(again.column(columns::kSigmaZ), table.column(columns::kSigmaZ));
  std::filesystem::remove_all(dir);
}
