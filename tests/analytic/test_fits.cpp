// GSL fits: each recovers known parameters from synthetic data with noise, inside its stated
// errors (and, where cheap, the stated confidence level is checked by repetition).
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "analytic/fits.hpp"
#include "analytic/fjaer_model.hpp"

namespace ga = grainwave::analytic;

TEST(Fits, LinearFitOfExactData) {
  const std::vector<double> x{1, 2, 3, 4, 5};
  std::vector<double> y;
  for (double v : x) y.push_back(2.0 + 3.0 * v);
  const ga::LinearFit f = ga::fit_linear(x, y);
  EXPECT_NEAR(f.intercept, 2.0, 1e-12);
  EXPECT_NEAR(f.slope, 3.0, 1e-12);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(f.slope_error, 0.0, 1e-12);
  EXPECT_THROW(ga::fit_linear(std::vector<double>{1.0}, std::vector<double>{1.0}),
               std::invalid_argument);
}

TEST(Fits, PowerLawExponentConfidenceIntervalHasItsStatedCoverage) {
  // V = 1500 m/s (σ/MPa)^{1/4} with 0.5 % multiplicative noise, 20 stresses 1–30 MPa.
  std::mt19937_64 rng(20120517);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<double> sigma;
  for (int i = 0; i < 20; ++i) sigma.push_back(1e6 * std::pow(30.0, i / 19.0));
  int covered = 0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> v;
    for (double s : sigma) v.push_back(1500.0 * std::pow(s / 1e6, 0.25) * std::exp(noise(rng)));
    const ga::PowerLawFit f = ga::fit_power_law(sigma, v, 0.95);
    if (t == 0) {
      EXPECT_NEAR(f.exponent, 0.25, 3.0 * f.exponent_error);
      EXPECT_LT(f.exponent_error, 0.01);
      EXPECT_GT(f.r_squared, 0.99);
    }
    covered += f.exponent_low <= 0.25 && 0.25 <= f.exponent_high;
  }
  // Binomial(400, 0.95): standard deviation 1.1 %; accept ±3.3 %.
  EXPECT_NEAR(covered / double(trials), 0.95, 0.033);
}

TEST(Fits, InversePLineFromNoisyData) {
  // 1/P = 1/P_0 + P_1 σ_m with 1/P_0 = 1 GPa, P_1 = 2300, 2 % noise (docs/theory.md §4.5).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<double> sigma, inv_p;
  for (int i = 1; i <= 15; ++i) {
    sigma.push_back(1e6 * i);
    inv_p.push_back((1e9 + 2300.0 * 1e6 * i) * (1.0 + noise(rng)));
  }
  const ga::LinearFit f = ga::fit_linear(sigma, inv_p);
  EXPECT_NEAR(f.intercept, 1e9, 3.0 * f.intercept_error);
  EXPECT_NEAR(f.slope, 2300.0, 3.0 * f.slope_error);
  EXPECT_GT(f.r_squared, 0.98);
}

TEST(Fits, InversePFromTheModelsOwnModuliIsExactlyLinear) {
  // Eq (24) inverted from the hydrostatic K_static, K_dynamic of the Fjær model.
  ga::FjaerParameters par;
  par.inv_p0 = 0.8e9;
  par.p1 = 2500.0;
  const ga::FjaerModel model(par, ga::DynamicModuli::power_law(3e9, 2.2e9, 1e6, 0.5, 0.18));
  std::vector<double> sigma, inv_p;
  for (const auto& s : model.run(ga::FjaerPath::hydrostatic(1e6, {15e6}, 30)).samples) {
    sigma.push_back(s.sigma_m);
    inv_p.push_back(ga::inverse_p_from_moduli(s.k_static, s.k_dynamic));
  }
  const ga::LinearFit f = ga::fit_linear(sigma, inv_p);
  EXPECT_NEAR(f.intercept, 0.8e9, 1e-6 * 0.8e9);
  EXPECT_NEAR(f.slope, 2500.0, 1e-6 * 2500.0);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
}

TEST(Fits, MohrCoulombFromPeakStresses) {
  // c = 4.5 MPa, φ = 31°: σ_1 = 2c sqrt(N) + N σ_3, N = (1 + sin φ)/(1 − sin φ).
  const double c = 4.5e6, phi = 31.0 * std::numbers::pi / 180.0;
  const double n = (1 + std::sin(phi)) / (1 - std::sin(phi));
  std::vector<double> s3, exact;
  for (int i = 0; i < 8; ++i) {
    s3.push_back(2.5e6 * i);
    exact.push_back(2 * c * std::sqrt(n) + n * s3.back());
  }
  const ga::MohrCoulombFit e = ga::fit_mohr_coulomb(s3, exact);
  EXPECT_NEAR(e.cohesion, c, 1e-6 * c);
  EXPECT_NEAR(e.friction_angle, phi, 1e-9);
  EXPECT_NEAR(e.ucs, 2 * c * std::sqrt(n), 1e-3);
  // Noisy peaks (0.5 MPa): the stated standard errors (linear propagation, scaled by the
  // residual variance with n − 2 = 6 degrees of freedom) give 95 % Student-t intervals that
  // cover the truth 95 % of the time.
  std::mt19937_64 rng(31);
  std::normal_distribution<double> noise(0.0, 0.5e6);
  const double t95 = gsl_cdf_tdist_Pinv(0.975, 6.0);
  int cohesion_covered = 0, angle_covered = 0;
  const int trials = 400;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> noisy;
    for (double v : exact) noisy.push_back(v + noise(rng));
    const ga::MohrCoulombFit f = ga::fit_mohr_coulomb(s3, noisy);
    cohesion_covered += std::abs(f.cohesion - c) <= t95 * f.cohesion_error;
    angle_covered += std::abs(f.friction_angle - phi) <= t95 * f.friction_angle_error;
    if (trial == 0) {
      EXPECT_LT(f.friction_angle_error, 2.0 * std::numbers::pi / 180.0);
    }
  }
  EXPECT_NEAR(cohesion_covered / double(trials), 0.95, 0.033);
  EXPECT_NEAR(angle_covered / double(trials), 0.95, 0.033);
  // With two tests the envelope is exact but has no error estimate.
  const ga::MohrCoulombFit two = ga::fit_mohr_coulomb(std::vector<double>{2.5e6, 15e6},
                                                      std::vector<double>{exact[1], exact[6]});
  EXPECT_NEAR(two.friction_angle, phi, 1e-9);
  EXPECT_TRUE(std::isnan(two.cohesion_error));
}

TEST(Fits, FjaerParametersFromNoisyStressStrainRecords) {
  // Synthetic laboratory programme with the docs/theory.md §4.5 indicative model: a hydrostatic
  // test to 20 MPa and triaxial tests at 2 and 10 MPa up to 95 % of the peak strain. Noise:
  // 2 microstrain on strains, 0.05 MPa on stresses.
  ga::FjaerParameters truth;
  truth.inv_p0 = 1e9;
  truth.p1 = 2300.0;
  truth.d = 350e3;
  truth.beta_d = 1.5;
  const ga::DynamicModuli dynamic = ga::DynamicModuli::power_law(3e9, 2.2e9, 1e6, 0.5, 0.18);
  const ga::FjaerModel model(truth, dynamic);
  std::mt19937_64 rng(2012);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double strain_noise = 2e-6, stress_noise = 0.05e6;

  std::vector<ga::FjaerRecord> records;
  auto add_record = [&](ga::FjaerPath path, double noise_1, double noise_2) {
    ga::FjaerRecord record;
    record.path = path;
    record.noise_1 = noise_1;
    record.noise_2 = noise_2;
    for (const auto& s : model.run(path).samples) {
      if (s.event != ga::FjaerEvent::none) continue;
      const std::array<double, 2> r = ga::fjaer_responses(s);
      record.observations.push_back(
          {s.leg, s.control, r[0] + noise_1 * unit(rng), r[1] + noise_2 * unit(rng)});
    }
    records.push_back(record);
  };
  add_record(ga::FjaerPath::hydrostatic(0.5e6, {20e6}, 25), strain_noise, strain_noise);
  for (double confining : {2e6, 10e6}) {
    const ga::TriaxialSummary t = ga::triaxial_summary(model, confining, 0.05);
    ASSERT_TRUE(t.peak_found);
    add_record(ga::FjaerPath::triaxial(confining, {0.95 * t.peak.eps_z}, 25), stress_noise,
               strain_noise);
  }

  ga::FjaerParameters start = truth;  // 30 % off
  start.inv_p0 = 0.7e9;
  start.p1 = 3000.0;
  start.d = 250e3;
  start.beta_d = 1.0;
  const ga::FjaerFit fit = ga::fit_fjaer(records, start, dynamic);
  ASSERT_TRUE(fit.converged) << fit.status;
  const std::array<double, 4> expected{truth.inv_p0, truth.p1, truth.d, truth.beta_d};
  const char* names[4] = {"1/P_0", "P_1", "D", "beta_d"};
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ASSERT_TRUE(std::isfinite(fit.errors[k])) << names[i];
    EXPECT_NEAR(fit.values[k], expected[k], 3.0 * fit.errors[k]) << names[i];
    EXPECT_LT(fit.errors[k], 0.1 * expected[k]) << names[i];
  }
  // The weights were the true noise: χ²/dof ≈ 1.
  EXPECT_NEAR(fit.chi_squared / fit.degrees_of_freedom, 1.0, 0.35);

  // Fixing parameters: only D free, the others at the truth.
  const ga::FjaerFit only_d = ga::fit_fjaer(records, truth, dynamic, {false, false, true, false});
  EXPECT_NEAR(only_d.values[2], truth.d, 3.0 * only_d.errors[2]);
  EXPECT_TRUE(std::isnan(only_d.errors[0]));
}

// The straightness measure of the 1/P check (hydrostatic.inverse-p-linear): 0 for a line, and for
// sqrt(σ) at the paper suite's 1 MPa stages from 1 to 15 MPa, 0.147 (a line's R² there: 0.974).
TEST(ChordDeparture, ZeroForALineAndLargeForASquareRoot) {
  std::vector<double> x, line, root, bent;
  for (int i = 1; i <= 15; ++i) {
    x.push_back(i * 1e6);
    line.push_back(2.0 + 3e-6 * i * 1e6);
    root.push_back(std::sqrt(double(i)));
    bent.push_back(std::pow(double(i), 0.85));
  }
  EXPECT_NEAR(grainwave::analytic::chord_departure(x, line), 0.0, 1e-12);
  EXPECT_NEAR(grainwave::analytic::chord_departure(x, root), 0.1474, 1e-3);
  EXPECT_LT(grainwave::analytic::chord_departure(x, bent), 0.05);
  // Order does not matter: the chord runs between the smallest and largest x.
  std::vector<double> rx(x.rbegin(), x.rend()), ry(root.rbegin(), root.rend());
  EXPECT_DOUBLE_EQ(grainwave::analytic::chord_departure(rx, ry),
                   grainwave::analytic::chord_departure(x, root));
  EXPECT_TRUE(std::isnan(
      grainwave::analytic::chord_departure(std::vector<double>{1, 2}, std::vector<double>{1, 2})));
}
