// The quasi-static check on the paper's full-size specimen (4509 elements, porosity 0.39, the
// shipped verification/cases/triaxial-5MPa.yaml numerics): halving 0.2 /s changes the peak
// stress by < 2 % and E_50 by < 3 %. Label long: about 2 × the triaxial-5MPa case's wall time.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "case_rate_support.hpp"

TEST(QuasiStaticFullSize, HalvingTheStrainRateChangesPeakAndE50Little) {
  const auto dir = std::filesystem::temp_directory_path() / "grainwave-test-case-rate-full";
  std::filesystem::remove_all(dir);
  const auto r = grainwave::verification::testing::compare_rates(
      "{count: 4509, porosity: 0.39, seed: 1, genesis: {unbalanced_force_ratio: 0.03}}", dir, 2);
  EXPECT_LT(r.peak_change, 0.02);
  EXPECT_LT(r.e50_change, 0.03);
  EXPECT_LT(r.inertial_number, 1e-3);
  std::filesystem::remove_all(dir);
}
