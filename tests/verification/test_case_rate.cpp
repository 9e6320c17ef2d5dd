// Quasi-static check (docs/theory.md §6.5, the paper's own criterion) on a small specimen: halving
// the loading rate of the shipped triaxial numerics (density scaling to a 1 us step, 0.4 /s; the
// case verification/cases/triaxial-5MPa-small.yaml) changes E_50 by < 3 %, and the loading is
// quasi-static (inertial number < 1e-3). The peak's < 2 % is asserted on the full-size specimen
// only (test_case_rate_full.cpp, label long, and the rate-check case of the quick and paper
// suites: numerics.rate-peak 0.37 % and 1.7 % at 4509 elements), because a small specimen cannot
// resolve it. Measured peaks at 0.4 and 0.2 /s (MPa), each pair-kernel path:
//   600 elements:  scalar 35.94 / 35.31 (1.8 %), AVX-512 35.10 / 36.12 (2.8 %, the other sign)
//   1500 elements: scalar 33.69 / 32.86 (2.6 %), AVX-512 33.31 / 32.81 (1.5 %)
// Round-off alone moves the 600-element peak by 2.4 % at one rate (35.94 against 35.10), and
// the sign of the rate effect with it; at 1500 both paths see the peak rise 1.5-2.6 % with the
// rate, at the criterion's own size. The 200-element version of this test had been moved to 600
// for the same reason (the AVX-512 pair kernel's rounding took its peak change from < 2 % to
// 3.6 %). E_50 changes by 0.4 % / 2.1 % (600) and 0.07 % / 0.7 % (1500): asserted here.
#include <gtest/gtest.h>

#include <filesystem>

#include "case_rate_support.hpp"

TEST(QuasiStatic, HalvingTheStrainRateChangesE50LittleAndStaysQuasiStatic) {
  grainwave::verification::testing::expect_quasi_static(
      "{count: 600, porosity: 0.45, seed: 1, genesis: {unbalanced_force_ratio: 0.02}}",
      std::filesystem::temp_directory_path() / "grainwave-test-case-rate", 1, "plates",
      grainwave::verification::testing::PeakCriterion::reported);
}
