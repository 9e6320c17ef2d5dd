// Measured moduli of Li & Fjær (2012): dynamic (eqs 15, 19, 20, 23, 24) and static tangent
// moduli from a local fit of the stress–strain record (eqs 14, 17, 18, 21, 22; E_50, ν_50).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "verification/moduli.hpp"

namespace gv = grainwave::verification;

// Hand-computed for ρ = 2000 kg/m³, V_p = 2310 m/s, V_s = 1467 m/s (docs/theory.md §2.4, 10 MPa
// row: K 4.94 GPa, G 4.30 GPa, E 10.0 GPa):
//   K = 2000·2310² − (4/3)·2000·1467² = 10.6722e9 − 5.738904e9 = 4.933296e9 Pa
//   G = 2000·1467² = 4.304178e9 Pa
//   E = G (3·2310² − 4·1467²)/(2310² − 1467²) = 4.304178e9 · 7399944/3184011 = 1.0003319e10 Pa
//   ν = (5336100 − 2·2152089)/(2·3184011) = 0.1620475
TEST(DynamicModuli, Eq15BulkModulus) {
  EXPECT_NEAR(gv::bulk_modulus_dynamic(2000, 2310, 1467), 4.933296e9, 1e3);
}

TEST(DynamicModuli, Eq19YoungAndEq20Poisson) {
  EXPECT_NEAR(gv::shear_modulus_dynamic(2000, 1467), 4.304178e9, 1e3);
  EXPECT_NEAR(gv::young_modulus_dynamic(2000, 2310, 1467), 1.0003319e10, 1e4);
  EXPECT_NEAR(gv::poisson_ratio_dynamic(2310, 1467), 0.1620475, 1e-7);
}

TEST(DynamicModuli, Eqs15To20AreOneIsotropicSolid) {
  // E = 9KG/(3K + G) and ν = (3K − 2G)/(2(3K + G)) must hold between the paper's formulas.
  for (double vs : {800.0, 1200.0, 1500.0}) {
    const double vp = 2500.0, rho = 2100.0;
    const double k = gv::bulk_modulus_dynamic(rho, vp, vs);
    const double g = gv::shear_modulus_dynamic(rho, vs);
    EXPECT_NEAR(gv::young_modulus_dynamic(rho, vp, vs) / (9 * k * g / (3 * k + g)), 1.0, 1e-12);
    EXPECT_NEAR(gv::poisson_ratio_dynamic(vp, vs), (3 * k - 2 * g) / (2 * (3 * k + g)), 1e-12);
  }
}

TEST(DynamicModuli, Eq23OedometricModulus) {
  EXPECT_DOUBLE_EQ(gv::oedometric_modulus_dynamic(2000, 2310), 2000.0 * 2310.0 * 2310.0);
  // H = K + 4G/3
  EXPECT_NEAR(gv::oedometric_modulus_dynamic(2000, 2310),
              gv::bulk_modulus_dynamic(2000, 2310, 1467) +
                  4.0 / 3.0 * gv::shear_modulus_dynamic(2000, 1467),
              1.0);
}

TEST(DynamicModuli, Eq24NonElasticCompliance) {
  // K_stat = 3 GPa, K_dyn = 5 GPa: P = 2e9/(3·5e9·3e9) = 4.444…e-11 1/Pa; zero when equal.
  EXPECT_NEAR(gv::nonelastic_compliance(3e9, 5e9), 2e9 / 45e18, 1e-24);
  EXPECT_DOUBLE_EQ(gv::nonelastic_compliance(4e9, 4e9), 0.0);
  // Equivalent form (1/3)(1/K_stat − 1/K_dyn).
  EXPECT_NEAR(gv::nonelastic_compliance(3e9, 5e9), (1 / 3e9 - 1 / 5e9) / 3, 1e-24);
}

TEST(LocalSlope, ExactForQuadraticRecordsAnywhere) {
  std::vector<double> x, y;
  for (int i = 0; i <= 200; ++i) {
    const double e = 1e-5 * i;
    x.push_back(e);
    y.push_back(3e6 + 5e9 * e - 2e13 * e * e);
  }
  for (double x0 : {0.0, 5e-4, 1e-3, 2e-3}) {  // both ends use one-sided windows
    const gv::LocalSlope s = gv::local_slope(x, y, x0, 2e-4);
    EXPECT_NEAR(s.slope, 5e9 - 4e13 * x0, 1e-3 * 5e9) << x0;
  }
}

TEST(LocalSlope, NoisyLinearSlopeInsideItsStatedError) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1e4);  // 10 kPa on a 10 MPa record
  std::vector<double> x, y;
  for (int i = 0; i < 400; ++i) {
    x.push_back(2.5e-6 * i);
    y.push_back(4e9 * x.back() + noise(rng));
  }
  const gv::LocalSlope s = gv::local_slope(x, y, 5e-4, 2.5e-4, 1);
  EXPECT_GT(s.standard_error, 0.0);
  EXPECT_LT(std::abs(s.slope - 4e9), 4 * s.standard_error);
  EXPECT_GT(s.points, 100u);
}

TEST(LocalSlope, RejectsWindowsWithTooFewSamples) {
  const std::vector<double> x{0, 1, 2, 3}, y{0, 1, 2, 3};
  EXPECT_THROW(gv::local_slope(x, y, 10.0, 0.5), std::invalid_argument);
  EXPECT_THROW(gv::local_slope(x, y, 1.0, 1.0, 2), std::invalid_argument);  // 3 samples, need 4
  EXPECT_NO_THROW(gv::local_slope(x, y, 1.0, 1.0, 1));
}

TEST(StaticModuli, Eq14Eq17Eq18OnAnIsotropicLinearRecord) {
  // Linear elastic solid, K = 4 GPa, E = 6 GPa, ν = 0.25 (then G = 2.4 GPa).
  std::vector<double> ev, sm, ez, sz, eh;
  for (int i = 0; i < 100; ++i) {
    const double s = 1e5 * i;
    sm.push_back(s);
    ev.push_back(s / 4e9);
    sz.push_back(s);
    ez.push_back(s / 6e9);
    eh.push_back(-0.25 * s / 6e9);
  }
  EXPECT_NEAR(gv::bulk_modulus_static(ev, sm, ev[50], 5e-4).slope, 4e9, 1.0);
  EXPECT_NEAR(gv::axial_modulus_static(ez, sz, ez[50], 3e-4).slope, 6e9, 1.0);
  EXPECT_NEAR(gv::poisson_ratio_static(ez, eh, ez[50], 3e-4).slope, 0.25, 1e-12);
}

TEST(StaticModuli, Eq21UniaxialStrainPoissonRatio) {
  // Isotropic Hooke with ε_h = 0: σ_h = ν/(1 − ν) σ_v, so ν = 0.2 gives dσ_h/dσ_v = 0.25.
  std::vector<double> sv, sh;
  for (int i = 0; i < 50; ++i) {
    sv.push_back(5e6 + 2e5 * i);
    sh.push_back(5e6 + 0.25 * 2e5 * i);
  }
  EXPECT_NEAR(gv::poisson_ratio_uniaxial_strain(sv, sh, 8e6, 1e6), 0.2, 1e-12);
}

TEST(StaticModuli, E50AndNu50AtHalfThePeakDifferentialStress) {
  // σ_z − σ_h = A ε e^{−ε/ε_p}: peak A ε_p/e at ε_p; ε_h = −(0.2 ε + 10 ε²).
  const double a = 5e9, ep = 0.01, sh = 5e6;
  std::vector<double> ez, eh, sz;
  for (int i = 0; i <= 3000; ++i) {
    const double e = 1e-5 * i;
    ez.push_back(e);
    sz.push_back(sh + a * e * std::exp(-e / ep));
    eh.push_back(-(0.2 * e + 10 * e * e));
  }
  const gv::TriaxialSummary t = gv::summarize_triaxial(ez, eh, sz, sh, 2e-4);
  EXPECT_NEAR(t.peak_axial_strain, ep, 1e-5);
  EXPECT_NEAR(t.peak_axial_stress, sh + a * ep / std::exp(1.0), 1.0);
  // Half peak on the rising branch: solve x e^{−x} = 1/(2e), x = ε/ε_p, by bisection.
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (mid * std::exp(-mid) < 0.5 / std::exp(1.0) ? lo : hi) = mid;
  }
  const double e50 = lo * ep;
  EXPECT_NEAR(t.eps_z50, e50, 1e-7);
  // A local quadratic fit is biased by the cubic term, relative error ~ (w/ε_p)² = 4e-4 here.
  EXPECT_NEAR(t.e50 / (a * std::exp(-lo) * (1 - lo)), 1.0, 4e-4);
  EXPECT_NEAR(t.nu50, 0.2 + 20 * e50, 1e-6);
}
