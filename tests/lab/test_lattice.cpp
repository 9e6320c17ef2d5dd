// The lattice builder (lab/lattice.hpp): site counts, neighbour shells, interior, the
// pre-compressed linear block in equilibrium with its walls, the plane-wave surface densities,
// and affine loading of a linear FCC lattice against C11 (docs/theory.md §7.4 (f)).
#include <gtest/gtest.h>

#include <cmath>

#include "lab/lattice.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;

namespace {
constexpr double kR = 0.5e-3;
}

TEST(Lattice, SitesNeighboursAndInterior) {
  const Lattice fcc = make_lattice({CubicLattice::face_centred_cubic, {4, 4, 3}, 2 * kR});
  EXPECT_EQ(fcc.sites.size(), 4u * 4 * 4 * 3);
  EXPECT_EQ(fcc.neighbours.size(), 12u);
  for (const Vec3& n : fcc.neighbours) EXPECT_NEAR(n.norm(), 2 * kR, 1e-15);
  EXPECT_NEAR(fcc.cube_edge, std::sqrt(2.0) * 2 * kR, 1e-15);
  EXPECT_NEAR(fcc.site_volume, std::pow(fcc.cube_edge, 3) / 4, 1e-20);
  EXPECT_NEAR(fcc.extent[0], 3.5 * fcc.cube_edge, 1e-15);
  // Interior one cube deep: every neighbour of an interior site is a site.
  const auto interior = fcc.interior(fcc.cube_edge);
  ASSERT_FALSE(interior.empty());
  for (int id : interior)
    for (const Vec3& n : fcc.neighbours) {
      const Vec3 x = fcc.sites[id] + n;
      bool found = false;
      for (const Vec3& s : fcc.sites) found = found || (s - x).norm() < 1e-12;
      EXPECT_TRUE(found);
    }
  const Lattice sc = make_lattice({CubicLattice::simple_cubic, {3, 3, 3}, 2 * kR});
  EXPECT_EQ(sc.sites.size(), 27u);
  EXPECT_EQ(sc.neighbours.size(), 6u);
  EXPECT_EQ(sc.interior(sc.cube_edge).size(), 1u);
  EXPECT_THROW(make_lattice({CubicLattice::simple_cubic, {0, 3, 3}, 2 * kR}),
               std::invalid_argument);
}

// The walls carry exactly what the missing neighbours would: interior and face particles start
// in equilibrium. Edge and corner particles do not (a neighbour beyond one face also pushed
// along the other face, which no wall replaces): the block is settled before a probe.
TEST(Lattice, PrecompressedBlockFacesStartInEquilibrium) {
  const Lattice l =
      make_lattice({CubicLattice::face_centred_cubic, {4, 3, 3}, 2 * kR * (1 - 1e-4)});
  LinearLatticeBlock block;
  block.plane_wave_faces = {false, true, true};
  Simulation sim = make_linear_lattice_block(l, block);
  sim.evaluate_forces();
  const double contact_force = block.normal_stiffness * 2 * kR * 1e-4;
  int faces_checked = 0, edges_unbalanced = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    int faces = 0;
    for (int a = 0; a < 3; ++a) {
      const double x = l.sites[i][a];
      faces += std::abs(x) < 1e-12 || std::abs(x - l.extent[a]) < 1e-12;
    }
    const double f = sim.force(int(i)).norm();
    if (faces <= 1) {
      EXPECT_LT(f, 1e-9 * contact_force) << "particle " << i;
      faces_checked += faces;
    } else {
      edges_unbalanced += f > 0.1 * contact_force;
    }
  }
  EXPECT_GT(faces_checked, 0);
  EXPECT_GT(edges_unbalanced, 0);
  // P wave along x: the 8 next-plane neighbours weigh alike; a particle on one lateral face lacks
  // 2 of them (density 3/4 ρ_s), on a lateral edge 4 (1/2 ρ_s); the interior keeps ρ_s.
  double lowest = block.density;
  for (double rho : sim.model().density) lowest = std::min(lowest, rho);
  EXPECT_NEAR(lowest, 0.5 * block.density, 1e-12 * block.density);
  for (int id : l.interior(l.cube_edge)) EXPECT_EQ(sim.model().density[id], block.density);
}

// Uniaxial affine strain of a linear FCC lattice: Δσ_xx = C11 ε = 2(k_n + k_t)/a_c ε.
TEST(Lattice, AffineUniaxialStrainGivesC11) {
  const double d = 2 * kR * (1 - 1e-6);
  const Lattice l = make_lattice({CubicLattice::face_centred_cubic, {4, 4, 4}, d});
  Model m;
  m.radius.assign(l.sites.size(), kR);
  m.density.assign(l.sites.size(), 2650.0);
  m.box.lo = Vec3::Constant(-1.0);
  m.box.hi = Vec3::Constant(1.0);
  m.wall_present.fill(false);
  const double kn = 1e7, kt = 3e6;
  m.pair_law = LawChoice<LinearLaw>{{kn, kt, 1e3, 1.0}};
  m.skin = 0.05 * kR;
  Simulation sim(m, l.sites);
  AffineLatticeLoading loading(sim, l, l.interior(l.cube_edge));
  const Eigen::Matrix3d s0 = loading.stress_at(Eigen::Matrix3d::Zero());
  Eigen::Matrix3d eps = Eigen::Matrix3d::Zero();
  eps(0, 0) = 1e-7;
  const Eigen::Matrix3d s1 = loading.stress_at(eps);
  const double c11 = 2 * (kn + kt) / l.cube_edge;
  EXPECT_NEAR((s1(0, 0) - s0(0, 0)) / 1e-7, c11, 1e-4 * c11);
  EXPECT_NEAR((s1(1, 1) - s0(1, 1)) / 1e-7, (kn - kt) / l.cube_edge, 1e-4 * c11);
  EXPECT_EQ(loading.strain()(0, 0), 1e-7);
}
