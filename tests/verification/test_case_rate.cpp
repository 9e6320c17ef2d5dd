// Quasi-static check (physics.md §6.5, the paper's own criterion): halving the loading rate of
// the shipped triaxial numerics (density scaling to a 1 us step, 0.2 /s; the case
// verification/cases/triaxial-5MPa-small.yaml) changes the peak stress by < 2 % and E_50 by
// < 3 %, on a small specimen.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"

using namespace grainwave::verification;

namespace {

const char* kCase = R"(name: rate
specimen:
  count: 200
  porosity: 0.46
  seed: 1
  genesis: {unbalanced_force_ratio: 0.02}
path:
  type: triaxial
  stress: 5 MPa
  stress_rate: 1000 MPa/s
  strain_rate: RATE
  until_strain: 0.015
stages:
  every_strain: 0.001
numerics:
  scaled_timestep: 1 us
  moduli_strain_window: 0.0005
)";

nlohmann::json triaxial(const std::string& rate, const std::filesystem::path& dir) {
  std::string text = kCase;
  text.replace(text.find("RATE"), 4, rate);
  const CaseSpec spec = read_case(ConfigSection::load_string(text, "rate.yaml"));
  RunOptions options;
  options.out = dir / rate.substr(0, 3);
  options.cache = dir / "cache";
  options.threads = 1;
  return run_case(spec, options)["segments"][1];
}

}  // namespace

TEST(QuasiStatic, HalvingTheStrainRateChangesPeakAndE50Little) {
  const auto dir = std::filesystem::temp_directory_path() / "grainwave-test-case-rate";
  std::filesystem::remove_all(dir);
  const nlohmann::json fast = triaxial("0.2 /s", dir);
  const nlohmann::json slow = triaxial("0.1 /s", dir);
  const double peak_fast = fast["peak_axial_stress_MPa"], peak_slow = slow["peak_axial_stress_MPa"];
  const double e50_fast = fast["E50_GPa"], e50_slow = slow["E50_GPa"];
  std::printf("peak %.4f / %.4f MPa, E50 %.4f / %.4f GPa, inertial number %.2g\n", peak_fast,
              peak_slow, e50_fast, e50_slow, fast["inertial_number"].get<double>());
  EXPECT_LT(std::abs(peak_fast - peak_slow) / peak_slow, 0.02);
  EXPECT_LT(std::abs(e50_fast - e50_slow) / e50_slow, 0.03);
  EXPECT_LT(fast["inertial_number"].get<double>(), 1e-3);
  std::filesystem::remove_all(dir);
}
