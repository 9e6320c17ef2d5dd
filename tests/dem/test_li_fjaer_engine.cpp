// The Li–Fjær law inside the engine.
//
// Hydrostatic compression of an FCC lattice (docs/theory.md §7.4 (g)): all 12 contacts of a site
// are identical and the motion is affine, so the pressure, the static (loading) and the dynamic
// (unloading) bulk moduli are known exactly:
//   per contact du = d0 dε, on loading dδ = (1 − f_p) du (eq 3 or eq 7), on unloading dδ = du;
//   P = 2√2 F/d² (d = d0 (1 − ε) the neighbour distance; = F/(√2 R²) at d = 2R),
//   K_dyn = √2 k_n/(3R), K_stat = (1 − f_p) K_dyn, to the geometric term F/d ≈ 1e-3 k_n.
// Exactly, with K = (1/3) dP/dε:  K = (2√2/3) (k d0/d² + 2 F d0/d³), k = k_n (unloading) or
// (1 − f_p) k_n (loading); the tests check the engine against this and it against docs/theory.md.
//
// Objectivity (docs/theory.md §7.4 (c)): a loaded bond moved as a rigid body keeps its forces.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <vector>

#include "dem/engine/simulation.hpp"
#include "dem_test_support.hpp"
#include "lab/lattice.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;

namespace {

constexpr double kR = 0.5e-3;
constexpr double kD0 = 2 * kR;  // neighbour distance: spheres exactly touching
constexpr double kDt = 1e-7;

Lattice fcc(int cells) {
  return make_lattice({CubicLattice::face_centred_cubic, {cells, cells, cells}, kD0});
}

// The lattice in the engine, pair law Li–Fjær, no walls; bonded at zero force if asked.
struct LatticeRun {
  Lattice lattice = fcc(3);
  Simulation sim;
  AffineLatticeLoading loading;

  LatticeRun(const LiFjaerLaw::Params& p, bool bonded)
      : sim(model(p), lattice.sites),
        loading(sim, lattice, lattice.interior(lattice.cube_edge), kDt) {
    if (bonded) {
      EXPECT_EQ(sim.bond_touching_pairs(1e-9 * kR), touching_pairs());
    }
  }
  Model model(const LiFjaerLaw::Params& p) const {
    Model m;
    m.radius.assign(lattice.sites.size(), kR);
    m.density.assign(lattice.sites.size(), 2650.0);
    m.box.lo = Vec3::Constant(-1.0);
    m.box.hi = Vec3::Constant(1.0);
    grainwave::dem::testing::no_walls(m);
    m.pair_law = LawChoice<LiFjaerLaw>{p};
    m.skin = 0.05 * kR;
    return m;
  }
  int touching_pairs() const {
    int n = 0;
    for (std::size_t a = 0; a < lattice.sites.size(); ++a)
      for (std::size_t b = a + 1; b < lattice.sites.size(); ++b)
        n += std::abs((lattice.sites[a] - lattice.sites[b]).norm() - kD0) < 1e-9 * kD0;
    return n;
  }

  // Pressure of the interior sites (all 12 neighbours present) at linear strain ε.
  double pressure_at(double eps) { return loading.pressure_at(eps); }
};

struct Constants {
  double k_c, k_b;
};
Constants constants(const LiFjaerLaw::Params& p) {  // equal spheres: π r²/(2r) = π r/2
  const double pi = std::numbers::pi;
  return {p.a_k * p.G_s * pi * kR / (2 * (1 - p.nu_s)), p.E_b * pi * kR / 2};
}

double exact_pressure(double force, double eps) {
  const double d = kD0 * (1.0 - eps);
  return 2.0 * std::sqrt(2.0) * force / (d * d);
}

// K = (1/3) dP/dε for a contact stiffness k = dF/du along the path, at force F and strain ε.
double exact_bulk_modulus(double k, double force, double eps) {
  const double d = kD0 * (1.0 - eps);
  return 2.0 * std::sqrt(2.0) / 3.0 * (k * kD0 / (d * d) + 2.0 * force * kD0 / (d * d * d));
}

}  // namespace

// Eqs (6), (7): the bonded lattice. Loading is exact step by step (constant fraction p_b):
// δ = (1 − p_b) d0 ε; then K_stat = (1 − p_b) K_dyn and K_dyn = √2 k_n/(3R), k_n = sqrt(k_b² +
// 4k_cF).
TEST(LiFjaerLattice, BondedFccHydrostaticStaticAndDynamicBulkModuli) {
  const LiFjaerLaw::Params p;  // σ_n ≈ 6 MPa: far from every strength of eq (9)
  const Constants c = constants(p);
  LatticeRun run(p, true);
  const int steps = 200;
  const double eps_max = 1e-3, de = eps_max / steps;
  double pressure = 0.0, previous = 0.0;
  for (int s = 1; s <= steps; ++s) {
    previous = pressure;
    pressure = run.pressure_at(s * de);
    const double delta = (1 - p.p_b) * kD0 * s * de;
    const double force = c.k_c * delta * delta + c.k_b * delta;
    ASSERT_NEAR(pressure, exact_pressure(force, s * de), 1e-9 * exact_pressure(force, s * de))
        << "step " << s;
  }
  // Loading secant over the last step; the exact loading path is known, so is its secant.
  auto loading_force = [&](double eps) {
    const double delta = (1 - p.p_b) * kD0 * eps;
    return c.k_c * delta * delta + c.k_b * delta;
  };
  const double k_static = (pressure - previous) / (3 * de);
  const double k_static_exact = (exact_pressure(loading_force(eps_max), eps_max) -
                                 exact_pressure(loading_force(eps_max - de), eps_max - de)) /
                                (3 * de);
  EXPECT_NEAR(k_static, k_static_exact, 1e-6 * k_static_exact);

  // Dynamic: a small elastic unloading step.
  const double force = loading_force(eps_max);
  const double k_n = std::sqrt(c.k_b * c.k_b + 4 * c.k_c * force);  // 2 k_c δ + k_b
  const double small = 1e-8;
  const double k_dynamic = (pressure - run.pressure_at(eps_max - small)) / (3 * small);
  EXPECT_NEAR(k_dynamic, exact_bulk_modulus(k_n, force, eps_max), 1e-4 * k_dynamic);
  // docs/theory.md §7.4 (g), which leaves out the geometric terms (≈ 1e-3 here).
  const double k_dyn_physics = std::sqrt(2.0) * k_n / (3 * kR);
  EXPECT_NEAR(k_dynamic, k_dyn_physics, 3e-3 * k_dyn_physics);
  EXPECT_NEAR(k_static, (1 - p.p_b) * k_dyn_physics, 5e-3 * k_dyn_physics);
  EXPECT_NEAR(k_static / k_dynamic, 1 - p.p_b, 3e-3);
  // Eq (24): P = f_p / (3 (1 − f_p) K_dyn).
  const double compliance = (1 / k_static - 1 / k_dynamic) / 3;
  EXPECT_NEAR(compliance * 3 * (1 - p.p_b) * k_dynamic / p.p_b, 1.0, 1e-2);
  EXPECT_EQ(run.sim.contact_count(), run.touching_pairs());
}

// Eqs (1), (3): the unbonded lattice, plastic fraction f_p(F) of eq (3): K_stat = (1 − f_p(F))
// K_dyn with K_dyn = √2 · 2 sqrt(k_c F)/(3R).
TEST(LiFjaerLattice, UnbondedFccHydrostaticStaticAndDynamicBulkModuli) {
  const LiFjaerLaw::Params p;
  const Constants c = constants(p);
  LatticeRun run(p, false);
  const int steps = 800;
  const double eps_max = 8e-3, de = eps_max / steps;
  double pressure = 0.0, previous = 0.0;
  for (int s = 1; s <= steps; ++s) {
    previous = pressure;
    pressure = run.pressure_at(s * de);
  }
  const double k_static = (pressure - previous) / (3 * de);
  const double d = kD0 * (1 - eps_max);
  const double force = pressure * d * d / (2 * std::sqrt(2.0));  // P = 2√2 F/d²
  const double small = 1e-9;
  const double k_dynamic = (pressure - run.pressure_at(eps_max - small)) / (3 * small);
  const double k_n = 2 * std::sqrt(c.k_c * force);  // 2 k_c δ
  auto f_p = [&](double f) { return p.p_b + (p.p_a - p.p_b) / (p.p_c * f + 1); };
  ASSERT_GT(p.p_c * force, 1.0);  // well inside the transition of eq (3)
  EXPECT_NEAR(k_dynamic, exact_bulk_modulus(k_n, force, eps_max), 1e-4 * k_dynamic);
  // Loading: the secant of the last step is the tangent at its middle with f_p taken at the force
  // of the previous step (the explicit update of eq 3), to second order in the step ...
  const double d_prev = kD0 * (1 - (eps_max - de));
  const double force_prev = previous * d_prev * d_prev / (2 * std::sqrt(2.0));
  const double force_mid = 0.5 * (force + force_prev);
  EXPECT_NEAR(k_static,
              exact_bulk_modulus((1 - f_p(force_prev)) * 2 * std::sqrt(c.k_c * force_mid),
                                 force_mid, eps_max - 0.5 * de),
              1e-4 * k_static);
  // ... and the continuous law's (1 − f_p(F)) k_n to first order.
  EXPECT_NEAR(k_static, exact_bulk_modulus((1 - f_p(force)) * k_n, force, eps_max),
              5e-3 * k_static);
  // docs/theory.md §7.4 (g) leaves out the geometric factor (d0/d)² (1 + 2F/(k d)): 2 % at ε = 0.8
  // %.
  const double k_dyn_physics = std::sqrt(2.0) * k_n / (3 * kR);
  EXPECT_NEAR(k_dynamic, k_dyn_physics, 2.5e-2 * k_dyn_physics);
  EXPECT_NEAR(k_static / k_dynamic, 1 - f_p(force), 5e-3);
}

// Physics.md §7.4 (c) in the engine: a bonded pair, loaded in compression and shear, then moved
// as a rigid body (translation plus a quarter turn about an oblique axis in 2000 steps): F_n and
// |F_s| stay, and the contact force turns with the pair (the engine's objective rotation of the
// stored shear force is first order per step, hence the direction tolerance).
TEST(LiFjaerEngine, RigidBodyMotionOfABondedPairChangesNoForce) {
  const LiFjaerLaw::Params p;
  Model m;
  m.radius = {kR, 0.8 * kR};
  m.density = {2650.0, 2650.0};
  m.box.lo = Vec3::Constant(-1.0);
  m.box.hi = Vec3::Constant(1.0);
  grainwave::dem::testing::no_walls(m);
  m.pair_law = LawChoice<LiFjaerLaw>{p};
  m.skin = 0.05 * kR;
  const Vec3 n0 = Vec3(1.0, 2.0, 2.0) / 3.0, t0 = Vec3(2.0, 1.0, -2.0) / 3.0;
  const double u0 = 1e-6, rsum = 1.8 * kR;
  std::vector<Vec3> x = {Vec3::Zero(), (rsum - u0) * n0};
  Simulation sim(m, x);
  sim.controls().fixed_timestep = kDt;
  ASSERT_EQ(sim.bond_touching_pairs(0.0), 1);

  // Load: approach by 1 µm and shear j by 0.3 µm along t0 in one step.
  const Vec3 dx_j = -1e-6 * n0 + 0.3e-6 * t0;
  x[1] += dx_j;
  sim.set_position(1, x[1]);
  sim.set_velocity(1, dx_j / kDt);
  sim.evaluate_forces();
  ASSERT_EQ(sim.contacts().size(), 1u);
  const ContactInfo loaded = sim.contacts()[0];
  ASSERT_GT(loaded.normal_force, 0.0);
  ASSERT_GT(loaded.shear_force.norm(), 1e-3 * loaded.normal_force);

  // Rigid motion about the pair's centre: x → c + V t + R(t)(x − c), v = V + ω × (x − c), spin ω.
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized(), velocity(0.2, 0.1, -0.3);
  const int steps = 2000;
  const double omega = (std::numbers::pi / 2) / (steps * kDt);
  const Vec3 centre = 0.5 * (x[0] + x[1]);
  for (int s = 1; s <= steps; ++s) {
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(omega * kDt * s, axis).toRotationMatrix();
    const Vec3 c = centre + velocity * kDt * s;
    for (int id = 0; id < 2; ++id) {
      const Vec3 xi = c + rot * (x[id] - centre);
      sim.set_position(id, xi);
      sim.set_velocity(id, velocity + omega * axis.cross(xi - c));
      sim.set_spin(id, omega * axis);
    }
    sim.evaluate_forces();
  }
  const Eigen::Matrix3d total = Eigen::AngleAxisd(std::numbers::pi / 2, axis).toRotationMatrix();
  const ContactInfo moved = sim.contacts()[0];
  EXPECT_NEAR(moved.normal_force, loaded.normal_force, 1e-9 * loaded.normal_force);
  EXPECT_NEAR(moved.shear_force.norm(), loaded.shear_force.norm(),
              1e-9 * loaded.shear_force.norm());
  EXPECT_LT((moved.normal - total * loaded.normal).norm(), 1e-12);
  EXPECT_LT((moved.shear_force - total * loaded.shear_force).norm(),
            1e-3 * loaded.shear_force.norm());
}
