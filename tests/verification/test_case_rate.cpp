// Quasi-static check (docs/theory.md §6.5, the paper's own criterion): halving the loading rate of
// the shipped triaxial numerics (density scaling to a 1 us step, 0.4 /s; the case
// verification/cases/triaxial-5MPa-small.yaml) changes the peak stress by < 2 % and E_50 by
// < 3 %, on a small specimen (the full-size check: test_case_rate_full.cpp, label long). 600
// elements, not 200: at 200 the peak moves by several per cent with round-off alone (the AVX-512
// pair kernel's other rounding took the 200-element peak change from < 2 % to 3.6 %, at the same
// physics), which hides a 2 % rate effect; at 600: 1.7 % peak, 1.0 % E_50 (30.43 / 29.92 MPa).
#include <gtest/gtest.h>

#include <filesystem>

#include "case_rate_support.hpp"

TEST(QuasiStatic, HalvingTheStrainRateChangesPeakAndE50Little) {
  grainwave::verification::testing::expect_quasi_static(
      "{count: 600, porosity: 0.45, seed: 1, genesis: {unbalanced_force_ratio: 0.02}}",
      std::filesystem::temp_directory_path() / "grainwave-test-case-rate", 1, "plates");
}
