// Quasi-static check (physics.md §6.5, the paper's own criterion): halving the loading rate of
// the shipped triaxial numerics (density scaling to a 1 us step, 0.2 /s; the case
// verification/cases/triaxial-5MPa-small.yaml) changes the peak stress by < 2 % and E_50 by
// < 3 %, on a small specimen (the full-size check: test_case_rate_full.cpp, label long).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "case_rate_support.hpp"

TEST(QuasiStatic, HalvingTheStrainRateChangesPeakAndE50Little) {
  const auto dir = std::filesystem::temp_directory_path() / "grainwave-test-case-rate";
  std::filesystem::remove_all(dir);
  const auto r = grainwave::verification::testing::compare_rates(
      "{count: 200, porosity: 0.46, seed: 1, genesis: {unbalanced_force_ratio: 0.02}}", dir, 1);
  EXPECT_LT(r.peak_change, 0.02);
  EXPECT_LT(r.e50_change, 0.03);
  EXPECT_LT(r.inertial_number, 1e-3);
  std::filesystem::remove_all(dir);
}
