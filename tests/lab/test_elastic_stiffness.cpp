// The relaxed 6×6 elastic stiffness (lab/elastic_stiffness.hpp): Voigt bookkeeping against a
// known anisotropic C, the moduli along an axis, the FCC lattice against its exact constants
// (analytic/lattice.hpp), and non-destructiveness on a bonded random specimen.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/lattice.hpp"
#include "lab/elastic_stiffness.hpp"
#include "lab/lattice.hpp"
#include "test_probe_specimen.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;

namespace {

// A fully populated, symmetric positive-definite C with distinct entries: any permutation of the
// Voigt order or a lost factor 2 of the engineering shears changes some entry by O(1).
Stiffness6 anisotropic_stiffness() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Stiffness6 a;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a(i, j) = u(rng);
  return 1e9 * (a * a.transpose() + 6.0 * Stiffness6::Identity());
}

TEST(ElasticStiffness, VoigtIncrementsRecoverAKnownStiffness) {
  const Stiffness6 c = anisotropic_stiffness();
  // Six independent, non-coordinate strain tests, their stresses σ = C:ε built as tensors.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1e-5, 1e-5);
  Stiffness6 stresses, strains;
  for (int k = 0; k < 6; ++k) {
    Voigt6 e;
    for (int i = 0; i < 6; ++i) e[i] = u(rng);
    const Eigen::Matrix3d eps = strain_from_voigt(e);
    strains.col(k) = voigt_strain(eps);
    const Voigt6 s = c * voigt_strain(eps);
    Eigen::Matrix3d sigma;
    sigma << s[0], s[5], s[4], s[5], s[1], s[3], s[4], s[3], s[2];
    stresses.col(k) = voigt_stress(sigma);
  }
  const Stiffness6 recovered = stiffness_from_increments(stresses, strains);
  // Round-off of a 6×6 solve with condition number ~10: 1e-12 of the largest entry.
  EXPECT_LT((recovered - c).cwiseAbs().maxCoeff(), 1e-12 * c.cwiseAbs().maxCoeff());
  // The tensor shear ε_yz enters Voigt as γ_yz = 2 ε_yz.
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(1, 2) = shear(2, 1) = 1e-5;
  EXPECT_DOUBLE_EQ(voigt_strain(shear)[3], 2e-5);
  EXPECT_THROW(stiffness_from_increments(stresses, Stiffness6::Zero()), std::invalid_argument);
}

// Isotropic C (λ, μ): M = λ + 2μ, G = μ, K = λ + 2μ/3, E = μ(3λ + 2μ)/(λ + μ), ν = λ/(2(λ + μ));
// and an orthotropic C whose three shear moduli differ, so that G picks the right pair per axis.
TEST(ElasticStiffness, ModuliAlongAnAxis) {
  const double lambda = 3e9, mu = 2e9;
  Stiffness6 c = Stiffness6::Zero();
  c.topLeftCorner<3, 3>().setConstant(lambda);
  for (int i = 0; i < 3; ++i) c(i, i) = lambda + 2 * mu, c(3 + i, 3 + i) = mu;
  const ElasticModuli m = moduli_along(c, 2);
  EXPECT_NEAR(m.p_wave, lambda + 2 * mu, 1e-6);
  EXPECT_NEAR(m.shear, mu, 1e-6);
  EXPECT_NEAR(m.bulk, lambda + 2 * mu / 3, 1e-6);
  EXPECT_NEAR(m.young, mu * (3 * lambda + 2 * mu) / (lambda + mu), 1e-3);
  EXPECT_NEAR(m.poisson, lambda / (2 * (lambda + mu)), 1e-12);
  c(3, 3) = 1e9;  // yz
  c(4, 4) = 2e9;  // xz
  c(5, 5) = 4e9;  // xy
  c(0, 0) = 9e9;
  EXPECT_DOUBLE_EQ(moduli_along(c, 2).shear, 1.5e9);  // C44, C55
  EXPECT_DOUBLE_EQ(moduli_along(c, 0).shear, 3.0e9);  // C55, C66
  EXPECT_DOUBLE_EQ(moduli_along(c, 1).shear, 2.5e9);  // C44, C66
  EXPECT_DOUBLE_EQ(moduli_along(c, 0).p_wave, 9e9);
  EXPECT_TRUE(std::isnan(moduli_along(Stiffness6::Zero(), 2).young));
}

// A linear FCC block, pre-compressed by δ/d = 1e-4 between its walls: on a Bravais lattice every
// site is a centre of symmetry, so the relaxed response is the affine one and C is the lattice's
// C11 = 2(k_n + k_t)/a_c, C12 = (k_n − k_t)/a_c, C44 = (k_n + k_t)/a_c (k_t/k_n = 0.3: all three
// differ, and C44 ≠ C11 also catches a lost factor 2 of γ). The interior region's faces lie midway
// between (100) planes, where the branch-weighted region sum is exact, and two planes per face
// are clamped (spins too: free layer spins let the outer planes turn under shear and strained the
// interior 0.3 % less than imposed). Tolerance 1e-3 of each constant: the exact constants leave
// out the initial-force terms, of the order of the pressure P = 2√2 F/d² (P/C11 = 1.5e-4,
// P/C44 = 3.1e-4, P/C12 = 5.7e-4 here); the relaxation changes nothing at equilibrium.
TEST(ElasticStiffness, FccLatticeGivesItsExactConstants) {
  const double radius = 0.5e-3, d = 2 * radius * (1 - 1e-4);
  const Lattice lattice = make_lattice({CubicLattice::face_centred_cubic, {6, 6, 6}, d});
  LinearLatticeBlock block;
  block.radius = radius;
  block.shear_stiffness = 0.3 * block.normal_stiffness;
  Simulation sim = make_linear_lattice_block(lattice, block);
  sim.set_threads(2);
  const double plane_spacing = lattice.cube_edge / 2;
  StiffnessOptions o;
  o.boundary_layer = -sim.wall_box().lo[0] + 1.5 * plane_spacing;  // first plane at x = 0
  const ElasticStiffness r = elastic_stiffness(sim, o);
  EXPECT_TRUE(elastic_stiffness_unfit(sim, o).empty());
  EXPECT_EQ(r.interior_particles, 256);  // 8 planes per axis, half the simple-cubic sites
  EXPECT_TRUE(r.converged);
  const auto exact =
      grainwave::analytic::fcc_elastic_constants(block.normal_stiffness, block.shear_stiffness, d);
  const Stiffness6& c = r.stiffness;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c(i, i), exact.c11, 1e-3 * exact.c11) << i;
    EXPECT_NEAR(c(3 + i, 3 + i), exact.c44, 1e-3 * exact.c44) << i;
    for (int j = 0; j < 3; ++j) {
      if (j != i) {
        EXPECT_NEAR(c(i, j), exact.c12, 1e-3 * exact.c12) << i << j;
      }
    }
  }
  // Cubic symmetry: no normal–shear or shear–shear coupling (1e-3 of C11, the same reason).
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      if ((i >= 3 || j >= 3) && i != j) {
        EXPECT_NEAR(c(i, j), 0.0, 1e-3 * exact.c11) << i << j;
      }
    }
  EXPECT_LT(r.asymmetry, 1e-3);
  const ElasticModuli m = r.along(2);
  EXPECT_NEAR(m.bulk, exact.bulk_modulus(), 1e-3 * exact.bulk_modulus());
  EXPECT_NEAR(m.poisson, exact.c12 / (exact.c11 + exact.c12), 2e-3);
}

// On a bonded random specimen (Li–Fjær, plasticity switch): the call leaves the state bitwise as
// it was (and the law's parameters), the continuation equals a twin's, and the relaxed moduli
// are those of a stable elastic solid (positive K, G, M; 0 < ν < 0.5; M > K).
TEST(ElasticStiffness, NonDestructiveOnABondedSpecimen) {
  Simulation a = probe_testing::bonded_specimen(8, 8, 8, 512, 1e6, 300);
  Simulation b = probe_testing::bonded_specimen(8, 8, 8, 512, 1e6, 300);
  a.set_threads(2);
  b.set_threads(2);
  ASSERT_EQ(a.state_hash(), b.state_hash());
  const auto before = a.state_hash();
  const auto model_hash = a.model().hash();
  StiffnessOptions o;
  o.relax_max_steps = 300;
  const ElasticStiffness r = elastic_stiffness(a, o);
  EXPECT_TRUE(r.plasticity_frozen);
  EXPECT_EQ(a.state_hash(), before);
  EXPECT_EQ(a.model().hash(), model_hash);
  EXPECT_GT(r.interior_particles, 20);
  const ElasticModuli m = r.along(2);
  EXPECT_GT(m.bulk, 0.0);
  EXPECT_GT(m.shear, 0.0);
  EXPECT_GT(m.p_wave, m.bulk);
  EXPECT_GT(m.poisson, 0.0);
  EXPECT_LT(m.poisson, 0.5);
  a.run(100);
  b.run(100);
  EXPECT_EQ(a.state_hash(), b.state_hash());
}

TEST(ElasticStiffness, RejectsBadOptions) {
  const Lattice lattice =
      make_lattice({CubicLattice::face_centred_cubic, {3, 3, 3}, 1e-3 * (1 - 1e-4)});
  Simulation sim = make_linear_lattice_block(lattice, {});
  StiffnessOptions o;
  o.strain_increment = 0.0;
  EXPECT_THROW(elastic_stiffness(sim, o), std::invalid_argument);
  o = {};
  o.boundary_layer = 1.0;  // wider than the block
  EXPECT_FALSE(elastic_stiffness_unfit(sim, o).empty());
  EXPECT_THROW(elastic_stiffness(sim, o), std::invalid_argument);
  o.boundary_layer = 0.0;  // 1.5 diameters: the 3-cell block keeps 4 sites inside it
  EXPECT_NE(elastic_stiffness_unfit(sim, o).find("at least 20"), std::string::npos);
}

}  // namespace
