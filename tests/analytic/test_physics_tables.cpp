// The numeric tables of docs/theory.md recomputed from the models: §3.2 (Hertz–Mindlin pack with
// the paper's grain constants) and §2.4 (a_k calibration and the affine table of the bonded law).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analytic/contact_laws.hpp"
#include "analytic/effective_medium.hpp"
#include "analytic/plastic_overlap.hpp"

namespace ga = grainwave::analytic;

namespace {
const ga::GrainProperties kGrain{41e9, 0.1, 3310.0};  // G_s, ν_s of Table 1
}

TEST(PhysicsTables, HertzMindlinTableOfSection3_2) {
  // C = 6, φ = 0.39. Printed to two decimals (GPa): allow half a unit of the last digit.
  // One entry of docs/theory.md is off by one in the last digit: G smooth at 30 MPa is
  // printed 1.01, but G_smooth = (3/5) K_HM = 0.6 × 1.6744 = 1.0047 GPa, i.e. 1.00. The corrected
  // value is used.
  struct Row {
    double p_mpa, k, g_rough, g_smooth;
  };
  const std::vector<Row> table{{1, 0.54, 0.78, 0.32},
                               {5, 0.92, 1.34, 0.55},
                               {10, 1.16, 1.69, 0.70},
                               {15, 1.33, 1.93, 0.80},
                               {30, 1.67, 2.43, 1.00}};
  const ga::PackProperties pack{0.39, ga::Coordination::constant(6.0)};
  for (const Row& row : table) {
    const double p = row.p_mpa * 1e6;
    const auto rough = ga::effective_moduli(ga::HertzMindlin{1.0}, kGrain, pack, p);
    const auto smooth = ga::effective_moduli(ga::HertzMindlin{0.0}, kGrain, pack, p);
    EXPECT_NEAR(rough.bulk_modulus / 1e9, row.k, 0.0051) << row.p_mpa << " MPa";
    EXPECT_NEAR(rough.shear_modulus / 1e9, row.g_rough, 0.0051) << row.p_mpa << " MPa";
    EXPECT_NEAR(smooth.shear_modulus / 1e9, row.g_smooth, 0.0051) << row.p_mpa << " MPa";
  }
}

TEST(PhysicsTables, BondedAffineTableOfSection2_4) {
  // r̄ = 0.5 mm, Z = 5, a_k = 1.512e5 /m, E_b = 4 GPa, b_b = 2, φ = 0.39, ρ = 2000 kg/m³
  // (ρ_s = 2000/(1 − 0.39)). 1 % tolerance on every column, as docs/theory.md asks; p_c F and f_p
  // (eq 3 at the mean contact force) as well.
  struct Row {
    double p_mpa, k, g, e, vp, vs, pc_f, f_p;
  };
  const std::vector<Row> table{{1, 1.84, 1.74, 3.97, 1442, 933, 0.15, 0.82},
                               {2, 2.39, 2.20, 5.05, 1631, 1048, 0.31, 0.76},
                               {5, 3.56, 3.17, 7.33, 1973, 1259, 0.77, 0.64},
                               {10, 4.94, 4.30, 10.0, 2310, 1467, 1.54, 0.54},
                               {15, 6.00, 5.18, 12.1, 2541, 1610, 2.32, 0.48},
                               {30, 8.43, 7.18, 16.8, 3000, 1895, 4.64, 0.41}};
  const ga::Power2Bonded model{1.512e5, 0.5e-3, 4e9, 2.0};
  const ga::PackProperties pack{0.39, ga::Coordination::constant(5.0)};
  const ga::GrainProperties grain{41e9, 0.1, 2000.0 / (1.0 - 0.39)};
  const double k_c = ga::power2_contact_coefficient(model.a_k, 41e9, 0.1, 0.5e-3, 0.5e-3);
  const ga::PlasticOverlapLaw unbonded = ga::PlasticOverlapLaw::unbonded(k_c);
  for (const Row& row : table) {
    const double p = row.p_mpa * 1e6;
    const auto m = ga::effective_moduli(model, grain, pack, p);
    const double tol = 0.01;
    EXPECT_NEAR(m.density, 2000.0, 1e-9);
    EXPECT_NEAR(m.bulk_modulus / 1e9, row.k, tol * row.k) << row.p_mpa << " MPa";
    EXPECT_NEAR(m.shear_modulus / 1e9, row.g, tol * row.g) << row.p_mpa << " MPa";
    EXPECT_NEAR(m.youngs_modulus / 1e9, row.e, tol * row.e) << row.p_mpa << " MPa";
    EXPECT_NEAR(m.vp, row.vp, tol * row.vp) << row.p_mpa << " MPa";
    EXPECT_NEAR(m.vs, row.vs, tol * row.vs) << row.p_mpa << " MPa";
    const double force = ga::mean_contact_force(p, 0.5e-3, 5.0, 0.39);
    // p_c F is printed with two decimals: 0.1545 appears as 0.15 (3 % off), so compare to
    // half a unit of the last digit instead of 1 %.
    EXPECT_NEAR(0.15 * force, row.pc_f, 0.0051) << row.p_mpa << " MPa";
    const double f_p =
        unbonded.plastic_fraction(ga::Power2UnbondedContact{k_c}.overlap_for_force(force));
    EXPECT_NEAR(f_p, row.f_p, 0.0051) << row.p_mpa << " MPa";
  }
}

TEST(PhysicsTables, AkCalibrationTableOfSection2_4) {
  // Each row's a_k should give E_dyn(10 MPa) ≈ 10 GPa in the affine bonded estimate. The other
  // columns are printed to two significant digits: compare to half a unit of the last digit.
  struct Row {
    double r, z, a_k, a_k_bar, k_c, k_b, force, delta_over_r;
    double a_k_bar_step, k_c_step, k_b_step, force_step;
  };
  const std::vector<Row> table{
      {0.5e-3, 5, 1.5e5, 76, 5.4e12, 3.1e6, 10.3, 2.2e-3, 1, 0.1e12, 0.1e6, 0.1},
      {0.5e-3, 6, 1.2e5, 61, 4.3e12, 3.1e6, 8.6, 2.2e-3, 1, 0.1e12, 0.1e6, 0.1},
      {1.0e-3, 5, 7.6e4, 76, 5.4e12, 6.3e6, 41, 2.2e-3, 1, 0.1e12, 0.1e6, 1}};
  const ga::GrainProperties grain{41e9, 0.1, 2000.0 / (1.0 - 0.39)};
  for (const Row& row : table) {
    const ga::PackProperties pack{0.39, ga::Coordination::constant(row.z)};
    const ga::Power2Bonded model{row.a_k, row.r, 4e9, 2.0};
    const auto m = ga::effective_moduli(model, grain, pack, 10e6);
    EXPECT_NEAR(m.youngs_modulus, 10e9, 0.01 * 10e9) << row.r << " " << row.z;
    const double k_c = ga::power2_contact_coefficient(row.a_k, 41e9, 0.1, row.r, row.r);
    const double k_b = ga::bond_stiffness(4e9, row.r, row.r);
    const double force = ga::mean_contact_force(10e6, row.r, row.z, 0.39);
    ga::Power2BondedContact law;
    law.k_c = k_c;
    law.k_b = k_b;
    const double delta = law.overlap_for_force(force);
    // ā_k is printed rounded from the unrounded a_k (e.g. 1.512e5 → 76), so allow one unit.
    EXPECT_NEAR(row.a_k * row.r, row.a_k_bar, row.a_k_bar_step) << row.r << " " << row.z;
    EXPECT_NEAR(k_c, row.k_c, 0.5 * row.k_c_step) << row.r << " " << row.z;
    EXPECT_NEAR(k_b, row.k_b, 0.5 * row.k_b_step) << row.r << " " << row.z;
    EXPECT_NEAR(force, row.force, 0.5 * row.force_step) << row.r << " " << row.z;
    EXPECT_NEAR(delta / row.r, row.delta_over_r, 0.05e-3) << row.r << " " << row.z;
  }
}
