// Exact cubic-lattice answers (analytic/lattice.hpp) against the worked example of docs/theory.md
// §7.4 (f) (k_n = 1e7 N/m, k_t = 3e6 N/m, R = 0.5 mm, ρ_s = 3310 kg/m³, d = 2R) and the
// hydrostatic relations of §7.4 (g).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic/lattice.hpp"

namespace ga = grainwave::analytic;

namespace {
constexpr double kR = 0.5e-3, kKn = 1e7, kKt = 3e6;
double mass() {
  return 4.0 / 3.0 * std::numbers::pi * kR * kR * kR * 3310.0;
}
}  // namespace

TEST(LatticeAnalytic, FccConstantsAndSpeedsOfThePhysicsExample) {
  const auto c = ga::fcc_elastic_constants(kKn, kKt, 2 * kR);
  EXPECT_NEAR(c.c11, 18.4e9, 0.05e9);
  EXPECT_NEAR(c.c12, 4.95e9, 0.01e9);
  EXPECT_NEAR(c.c44, 9.19e9, 0.01e9);
  const double rho = ga::fcc_density(mass(), 2 * kR);
  EXPECT_NEAR(rho, 2451.0, 1.0);  // (π/(3√2)) ρ_s
  const ga::Fcc100Waves w{kKn, kKt, mass(), 2 * kR};
  EXPECT_NEAR(w.longitudinal_velocity(), 2739.0, 1.0);
  EXPECT_NEAR(w.transverse_velocity(), 1937.0, 1.0);
  EXPECT_NEAR(w.longitudinal_velocity(), std::sqrt(c.c11 / rho), 1e-9 * w.longitudinal_velocity());
  EXPECT_NEAR(w.transverse_velocity(), std::sqrt(c.c44 / rho), 1e-9 * w.transverse_velocity());
  EXPECT_NEAR(w.cutoff_frequency(), 1.23e6, 0.01e6);
}

TEST(LatticeAnalytic, Fcc100DispersionLimits) {
  const ga::Fcc100Waves w{kKn, kKt, mass(), 2 * kR};
  const double f_c = w.cutoff_frequency(), v0 = w.longitudinal_velocity();
  // Long-wave limit, and the chain values of §7.4 (d) at f/f_c = 0.5.
  EXPECT_NEAR(w.longitudinal_phase_velocity(1e-6 * f_c) / v0, 1.0, 1e-9);
  EXPECT_NEAR(w.longitudinal_group_velocity(1e-6 * f_c) / v0, 1.0, 1e-9);
  EXPECT_NEAR(w.longitudinal_phase_velocity(0.5 * f_c) / v0, 3.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(w.longitudinal_group_velocity(0.5 * f_c) / v0, std::sqrt(0.75), 1e-12);
}

TEST(LatticeAnalytic, SimpleCubicConstants) {
  const auto c = ga::simple_cubic_elastic_constants(kKn, kKt, 2 * kR);
  EXPECT_DOUBLE_EQ(c.c11, kKn / (2 * kR));
  EXPECT_DOUBLE_EQ(c.c12, 0.0);
  EXPECT_DOUBLE_EQ(c.c44, kKt / (4 * kR));
}

// §7.4 (g): P = F/(√2 R²) at d = 2R; K → √2 k_n/(3R) = (C11 + 2C12)/3 as F → 0, and the
// geometric terms (d0/d)² (1 + 2F/(k d)) otherwise.
TEST(LatticeAnalytic, FccHydrostaticPressureAndBulkModulus) {
  const double d0 = 2 * kR, force = 3.0;
  EXPECT_NEAR(ga::fcc_hydrostatic_pressure(force, d0), force / (std::sqrt(2.0) * kR * kR), 1e-6);
  const double k0 = ga::fcc_hydrostatic_bulk_modulus(kKn, 0.0, d0, d0);
  EXPECT_NEAR(k0, std::sqrt(2.0) * kKn / (3 * kR), 1e-9 * k0);
  EXPECT_NEAR(k0, ga::fcc_elastic_constants(kKn, kKt, d0).bulk_modulus(), 1e-9 * k0);
  const double d = 0.99 * d0;
  EXPECT_NEAR(ga::fcc_hydrostatic_bulk_modulus(kKn, force, d0, d),
              k0 * (d0 / d) * (d0 / d) * (1 + 2 * force / (kKn * d)), 1e-9 * k0);
  // K = (1/3) dP/dε along F = k d0 ε (numerical derivative).
  auto p = [&](double eps) { return ga::fcc_hydrostatic_pressure(kKn * d0 * eps, d0 * (1 - eps)); };
  const double eps = 1e-3, h = 1e-7;
  EXPECT_NEAR((p(eps + h) - p(eps - h)) / (6 * h),
              ga::fcc_hydrostatic_bulk_modulus(kKn, kKn * d0 * eps, d0, d0 * (1 - eps)), 1e-6 * k0);
}
