// FCC and simple-cubic lattices of linear normal + tangential springs under a homogeneous strain:
// the Love–Weber stress of the interior equals the affine value (docs/theory.md §7.4 (e), (f)).
//
// Two checks per lattice: (1) against the exact affine sum over one site's neighbours, evaluated
// independently here with the same kinematics (spring lengths from the deformed geometry), to
// round-off; (2) against the small-strain elastic constants C11, C12, C44 of docs/theory.md, to
// O(strain + pre-compression) ≈ 1e-5.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/engine/simulation.hpp"
#include "dem_test_support.hpp"
#include "lab/lattice.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;

namespace {

constexpr double kR = 0.5e-3;
constexpr double kKn = 1e7, kKt = 3e6;

void check_lattice(bool fcc) {
  const double overlap0 = 2e-9;  // pre-compression so that every neighbour is in contact
  const double d = 2 * kR - overlap0;
  const int cells = fcc ? 5 : 7;
  const Lattice lat =
      make_lattice({fcc ? CubicLattice::face_centred_cubic : CubicLattice::simple_cubic,
                    {cells, cells, cells},
                    d});
  const std::vector<std::int32_t> interior = lat.interior(lat.cube_edge);  // a full shell inside
  ASSERT_FALSE(interior.empty());
  // Compression-positive strain (x = (I − ε) x0), with a shear part.
  Eigen::Matrix3d eps;
  eps << 1.0e-6, 0.3e-6, -0.2e-6, 0.3e-6, -0.4e-6, 0.5e-6, -0.2e-6, 0.5e-6, 0.7e-6;
  const Eigen::Matrix3d deform = Eigen::Matrix3d::Identity() - eps;
  const double dt = 1e-7;

  Model m;
  m.radius.assign(lat.sites.size(), kR);
  m.density.assign(lat.sites.size(), 2650.0);
  m.box.lo = Vec3::Constant(-1.0);
  m.box.hi = Vec3::Constant(1.0);
  grainwave::dem::testing::no_walls(m);
  m.pair_law = LawChoice<LinearLaw>{{kKn, kKt, 1e3, 1.0}};  // μ large: no slip
  m.skin = 0.05 * kR;
  std::vector<Vec3> x;
  for (const Vec3& s : lat.sites) x.push_back(deform * s);
  Simulation sim(m, x);
  sim.controls().fixed_timestep = dt;
  // The step that brought the lattice from x0 to x: v = −ε x0 / Δt, spins 0.
  for (std::size_t s = 0; s < lat.sites.size(); ++s)
    sim.set_velocity(static_cast<int>(s), -(eps * lat.sites[s]) / dt);
  sim.evaluate_forces();
  const double volume = interior.size() * lat.site_volume * deform.determinant();
  const Eigen::Matrix3d sigma = sim.love_weber_stress(interior, volume);

  // (1) Exact affine value: σ = (1/v) Σ_nb (l/2) ⊗ F_on_nb, F = k_n u n − k_t Δs.
  Eigen::Matrix3d exact = Eigen::Matrix3d::Zero();
  for (const Vec3& l0 : lat.neighbours) {
    const Vec3 l = deform * l0;
    const double dist = l.norm();
    const Vec3 n = l / dist;
    const Vec3 du = -(eps * l0);  // relative displacement of the neighbour's contact point
    const Vec3 ds = du - du.dot(n) * n;
    const Vec3 f = kKn * (2 * kR - dist) * n - kKt * ds;
    exact += 0.5 * l * f.transpose();
  }
  exact /= lat.site_volume * deform.determinant();
  EXPECT_LT((sigma - exact).norm(), 1e-8 * exact.norm()) << "sigma\n"
                                                         << sigma << "\nexact\n"
                                                         << exact;

  // (2) Elastic constants (docs/theory.md §7.4 (e): SC; (f): FCC), increment over the pre-stress.
  const double a = lat.cube_edge;
  const double c11 = fcc ? 2 * (kKn + kKt) / a : kKn / a;
  const double c12 = fcc ? (kKn - kKt) / a : 0.0;
  const double c44 = fcc ? (kKn + kKt) / a : kKt / (2 * a);
  Eigen::Matrix3d affine;
  const double tr = eps.trace();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      affine(i, j) = i == j ? c11 * eps(i, i) + c12 * (tr - eps(i, i)) : 2 * c44 * eps(i, j);
  // Pre-stress of the undeformed lattice: isotropic, (1/v) Σ (l0/2) k_n δ0 n0.
  Eigen::Matrix3d pre = Eigen::Matrix3d::Zero();
  for (const Vec3& l0 : lat.neighbours)
    pre += 0.5 * l0 * (kKn * overlap0 * l0.normalized()).transpose();
  pre /= lat.site_volume;
  EXPECT_LT((sigma - pre - affine).norm(), 2e-5 * affine.norm()) << "increment\n"
                                                                 << (sigma - pre) << "\naffine\n"
                                                                 << affine;
}

}  // namespace

TEST(LatticeStress, SimpleCubicEqualsAffineValue) {
  check_lattice(false);
}
TEST(LatticeStress, FaceCentredCubicEqualsAffineValue) {
  check_lattice(true);
}
