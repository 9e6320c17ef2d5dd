// Contact closed forms (docs/theory.md §1.1–1.2, §3.5): Hertz–Mindlin, the paper's power-2 law
// unbonded and bonded (eq 6), their tangent stiffnesses and inverses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic/contact_laws.hpp"

namespace ga = grainwave::analytic;
using std::numbers::pi;

namespace {
// Central-difference derivative, for checking tangent stiffnesses.
template <class F>
double derivative(F f, double x) {
  const double h = 1e-5 * x;
  return (f(x + h) - f(x - h)) / (2.0 * h);
}
}  // namespace

TEST(HertzContact, IdenticalSpheresGiveEquationTwo) {
  const double g = 41e9, nu = 0.1, r = 0.5e-3, u = 1e-6;
  const ga::HertzPair pair = ga::HertzPair::identical(g, nu, r);
  EXPECT_NEAR(pair.effective_modulus, g / (1.0 - nu), 1e-6 * g);
  EXPECT_NEAR(pair.effective_shear_modulus, g / (2.0 * (2.0 - nu)), 1e-6 * g);
  EXPECT_DOUBLE_EQ(pair.effective_radius, r / 2.0);
  // Eq (2): F = 2 G sqrt(2r) u^{3/2} / (3(1 − ν)).
  const double eq2 = 2.0 * g * std::sqrt(2.0 * r) * std::pow(u, 1.5) / (3.0 * (1.0 - nu));
  EXPECT_NEAR(ga::hertz_normal_force(pair, u), eq2, 1e-12 * eq2);
}

TEST(HertzContact, StiffnessIsTheForceDerivativeAndInverseRoundTrips) {
  const ga::HertzPair pair = ga::HertzPair::of(41e9, 0.1, 0.4e-3, 30e9, 0.2, 0.6e-3);
  const double u = 2e-6;
  const double k = ga::hertz_normal_stiffness(pair, u);
  EXPECT_NEAR(k, derivative([&](double x) { return ga::hertz_normal_force(pair, x); }, u),
              1e-8 * k);
  const double f = ga::hertz_normal_force(pair, u);
  EXPECT_NEAR(ga::hertz_overlap_for_force(pair, f), u, 1e-12 * u);
  EXPECT_EQ(ga::hertz_normal_force(pair, -1e-6), 0.0);
  // Mindlin no slip: k_t = 8 G* a; for identical spheres k_t/k_n = 2(1 − ν)/(2 − ν).
  const ga::HertzPair same = ga::HertzPair::identical(41e9, 0.1, 0.5e-3);
  EXPECT_NEAR(ga::mindlin_tangential_stiffness(same, u) / ga::hertz_normal_stiffness(same, u),
              2.0 * 0.9 / 1.9, 1e-12);
}

TEST(Power2Contact, CoefficientsForEqualSpheres) {
  const double a_k = 1.5e5, g = 41e9, nu = 0.1, r = 0.5e-3;
  const double k_c = ga::power2_contact_coefficient(a_k, g, nu, r, r);
  EXPECT_NEAR(k_c, a_k * g * pi * r / (2.0 * (1.0 - nu)), 1e-9 * k_c);
  EXPECT_NEAR(k_c, 5.37e12, 0.005e12);  // docs/theory.md §7.4(b) example
  EXPECT_NEAR(ga::bond_stiffness(4e9, r, r), 4e9 * pi * r / 2.0, 1e-6);
  // r_small enters squared, the sum of radii once.
  EXPECT_NEAR(ga::bond_stiffness(4e9, 0.4e-3, 0.6e-3), 4e9 * pi * 0.16e-6 / 1e-3, 1e-6);
}

TEST(Power2Contact, UnbondedForceStiffnessesAndInverse) {
  const ga::Power2UnbondedContact law{5.4e12, 5.0};
  const double d = 1e-6;
  const ga::ContactResponse c = law.at(d);
  EXPECT_DOUBLE_EQ(c.normal_force, 5.4e12 * d * d);  // eq (1)
  EXPECT_NEAR(c.normal_stiffness, derivative([&](double x) { return law.at(x).normal_force; }, d),
              1e-8 * c.normal_stiffness);
  EXPECT_NEAR(c.shear_stiffness / c.normal_stiffness, 1.0 / (2.0 * 5.0), 1e-15);  // §1.1
  EXPECT_NEAR(law.overlap_for_force(c.normal_force), d, 1e-15);
  const ga::ContactResponse open = law.at(-1e-7);
  EXPECT_EQ(open.normal_force, 0.0);
  EXPECT_EQ(open.normal_stiffness, 0.0);
  EXPECT_EQ(open.shear_stiffness, 0.0);
}

TEST(Power2Contact, BondedEquationSixInCompressionAndTension) {
  ga::Power2BondedContact law;
  law.k_c = 5.4e12;
  law.k_b = 3.1e6;
  law.b_b = 2.0;
  law.h_p = 0.1;
  const double d = 1e-6;
  const ga::ContactResponse c = law.at(d);
  EXPECT_DOUBLE_EQ(c.normal_force, law.k_c * d * d + law.k_b * d);
  // Closed form of the tangent: k_n = sqrt(k_b² + 4 k_c F).
  EXPECT_NEAR(c.normal_stiffness, std::sqrt(law.k_b * law.k_b + 4.0 * law.k_c * c.normal_force),
              1e-9 * c.normal_stiffness);
  EXPECT_NEAR(c.normal_stiffness, derivative([&](double x) { return law.at(x).normal_force; }, d),
              1e-8 * c.normal_stiffness);
  // Shear: (k_c δ + k_b)/b_b = (k_n + k_b)/(2 b_b); eq (8a) carries 1 − h_p.
  EXPECT_NEAR(c.shear_stiffness, (c.normal_stiffness + law.k_b) / (2.0 * law.b_b),
              1e-9 * c.shear_stiffness);
  EXPECT_NEAR(law.at(d, true).shear_stiffness, 0.9 * c.shear_stiffness, 1e-9 * c.shear_stiffness);
  EXPECT_NEAR(law.overlap_for_force(c.normal_force), d, 1e-15);
  // Tension: cement only.
  const ga::ContactResponse t = law.at(-2e-7);
  EXPECT_DOUBLE_EQ(t.normal_force, -2e-7 * law.k_b);
  EXPECT_DOUBLE_EQ(t.normal_stiffness, law.k_b);
  EXPECT_DOUBLE_EQ(t.shear_stiffness, law.k_b / law.b_b);
  EXPECT_NEAR(law.overlap_for_force(t.normal_force), -2e-7, 1e-20);
  // The inverse stays accurate where k_c F ≪ k_b² (no cancellation).
  EXPECT_NEAR(law.overlap_for_force(law.at(1e-14).normal_force), 1e-14, 1e-26);
}
