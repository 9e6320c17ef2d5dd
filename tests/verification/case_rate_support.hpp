#pragma once
// The quasi-static rate check (docs/theory.md §6.5, the paper's own criterion) shared by the small
// (verification) and the full-size (long) tests: the shipped triaxial numerics (density scaling
// to a 1 us step) at a strain rate and at half of it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "verification/case_file.hpp"
#include "verification/case_runner.hpp"
#include "verification/config.hpp"

namespace grainwave::verification::testing {

// The triaxial segment's summary of the 5 MPa test on `specimen` (a YAML flow map) at `rate`, its
// moduli on `strain_measure` (a small specimen has no interior for the gauge: "plates").
inline nlohmann::json triaxial_at_rate(const std::string& specimen, const std::string& rate,
                                       const std::filesystem::path& dir, int threads,
                                       const std::string& strain_measure) {
  const std::string text = "name: rate\nspecimen: " + specimen +
                           "\npath: {type: triaxial, stress: 5 MPa, stress_rate: 1000 MPa/s, "
                           "strain_rate: " +
                           rate +
                           ", until_strain: 0.015}\n"
                           "stages: {every_strain: 0.001}\n"
                           "numerics: {scaled_timestep: 1 us, moduli_strain_window: 0.0005, "
                           "strain_measure: " +
                           strain_measure + "}\n";
  const CaseSpec spec = read_case(ConfigSection::load_string(text, "rate.yaml"));
  RunOptions options;
  options.out = dir / rate.substr(0, 3);
  options.cache = dir / "cache";
  options.threads = threads;
  return run_case(spec, options)["segments"][1];
}

struct RateComparison {
  double peak_change, e50_change, inertial_number;
};

inline RateComparison compare_rates(const std::string& specimen, const std::filesystem::path& dir,
                                    int threads, const std::string& strain_measure) {
  const nlohmann::json fast = triaxial_at_rate(specimen, "0.4 /s", dir, threads, strain_measure);
  const nlohmann::json slow = triaxial_at_rate(specimen, "0.2 /s", dir, threads, strain_measure);
  const double peak_fast = fast["peak_axial_stress_MPa"], peak_slow = slow["peak_axial_stress_MPa"];
  const double e50_fast = fast["E50_GPa"], e50_slow = slow["E50_GPa"];
  std::printf("peak %.4f / %.4f MPa, E50 %.4f / %.4f GPa, inertial number %.2g\n", peak_fast,
              peak_slow, e50_fast, e50_slow, fast["inertial_number"].get<double>());
  return {std::abs(peak_fast - peak_slow) / peak_slow, std::abs(e50_fast - e50_slow) / e50_slow,
          fast["inertial_number"].get<double>()};
}

// Whether the peak's 2 % criterion is asserted: only where the specimen resolves it (see the small
// test, tests/verification/test_case_rate.cpp).
enum class PeakCriterion { asserted, reported };

// The check itself: halving the shipped 0.4 /s changes the peak by < 2 % and E_50 by < 3 %, and the
// loading is quasi-static (inertial number < 1e-3). `dir` is a scratch folder, removed afterwards.
inline void expect_quasi_static(const std::string& specimen, const std::filesystem::path& dir,
                                int threads, const std::string& strain_measure,
                                PeakCriterion peak = PeakCriterion::asserted) {
  std::filesystem::remove_all(dir);
  const RateComparison r = compare_rates(specimen, dir, threads, strain_measure);
  if (peak == PeakCriterion::asserted) {
    EXPECT_LT(r.peak_change, 0.02);
  }
  EXPECT_LT(r.e50_change, 0.03);
  EXPECT_LT(r.inertial_number, 1e-3);
  std::filesystem::remove_all(dir);
}

}  // namespace grainwave::verification::testing
