// The quasi-static check on the paper's full-size specimen (4509 elements, porosity 0.39, the
// shipped verification/cases/triaxial-5MPa.yaml numerics): halving 0.4 /s changes the peak
// stress by < 2 % and E_50 by < 3 % (the paper suite's rate-check makes the same comparison: with
// the interior strain gauge and the calibrated bond strengths peak 33.21 / 33.17 MPa, E50 6.771 /
// 6.744 GPa). Label long: about 3 × the triaxial-5MPa case's wall time.
#include <gtest/gtest.h>

#include <filesystem>

#include "case_rate_support.hpp"

TEST(QuasiStaticFullSize, HalvingTheStrainRateChangesPeakAndE50Little) {
  grainwave::verification::testing::expect_quasi_static(
      "{count: 4509, porosity: 0.39, seed: 1}",
      std::filesystem::temp_directory_path() / "grainwave-test-case-rate-full", 2, "interior");
}
