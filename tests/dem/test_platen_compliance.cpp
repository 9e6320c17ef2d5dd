// Platen compliance: one layer of spheres squeezed between the two z plates, no sphere touching
// another, so the plates' approach is the wall contacts' overlap alone and has a closed form:
// gap = 2 r − 2 δ(F) with F the plate force per sphere, δ = F / k_n for the linear law and
// δ = (3 F / (4 E* √r))^{2/3} for Hertz–Mindlin against a flat plate (R* = r).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/engine/simulation.hpp"

using namespace grainwave::dem;

namespace {

constexpr double kRadius = 0.5e-3, kSpacing = 1.2e-3;  // spacing > 2 r: no pair contacts
constexpr int kSide = 4;

// The layer between plates that just touch it, x and y walls absent (the box's x, y extent is
// the plate area). Returns the per-sphere plate force and the plate gap after settling at σ_z.
struct Layer {
  double force_per_sphere = 0.0;
  double gap = 0.0;
};

Layer squeeze(const WallLaw& wall_law, double stress) {
  Model m;
  std::vector<Vec3> x;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      x.emplace_back(kSpacing * (i + 0.5), kSpacing * (j + 0.5), kRadius);
      m.radius.push_back(kRadius);
    }
  m.density.assign(m.radius.size(), 2650.0);
  m.box.lo = Vec3(0.0, 0.0, 0.0);
  m.box.hi = Vec3(kSide * kSpacing, kSide * kSpacing, 2.0 * kRadius);
  for (Wall w : {Wall::x_min, Wall::x_max, Wall::y_min, Wall::y_max})
    m.wall_present[static_cast<int>(w)] = false;
  m.pair_law = LawChoice<LinearLaw>{};
  m.wall_law = wall_law;
  Simulation sim(std::move(m), x);
  sim.controls().local_damping = 0.7;
  sim.set_wall_servo(Wall::z_min, stress, 0.5, 0.01);
  sim.set_wall_servo(Wall::z_max, stress, 0.5, 0.01);
  sim.run(20000);
  sim.set_wall_velocity(Wall::z_min, 0.0);
  sim.set_wall_velocity(Wall::z_max, 0.0);
  sim.run(20000);  // damped to rest at the held plates: the two overlaps of a sphere are equal
  const double area = kSide * kSpacing * kSide * kSpacing;
  Layer out;
  out.force_per_sphere = sim.wall_stress(Wall::z_max) * area / (kSide * kSide);
  out.gap = sim.wall_position(Wall::z_max) - sim.wall_position(Wall::z_min);
  return out;
}

}  // namespace

// The tolerance: the closed form is exact; what is left is the damped settle's residual motion
// and the servo having been stopped near (not at) its target, neither of which enters because
// the force is the measured one. 1e-6 of δ is ~1e-13 m, well above round-off of 1e-3 m gaps.
TEST(PlatenCompliance, LinearPlateOverlapIsForceOverStiffness) {
  LawChoice<LinearLaw> platen;
  platen.params.normal_stiffness = 1e8;  // N/m
  const Layer l = squeeze(platen, 5e6);
  const double delta = l.force_per_sphere / platen.params.normal_stiffness;
  ASSERT_GT(l.force_per_sphere, 0.0);
  EXPECT_NEAR(0.5 * (2.0 * kRadius - l.gap), delta, 1e-6 * delta);
}

TEST(PlatenCompliance, HertzMindlinPlateOverlapIsTheHertzClosedForm) {
  LawChoice<HertzMindlinLaw> platen;
  platen.params.youngs_modulus = 10e9;
  platen.params.poisson_ratio = 0.2;
  const Layer l = squeeze(platen, 5e6);
  const double e_star = HertzMindlinLaw::effective_modulus(platen.params);
  const double delta =
      std::pow(3.0 * l.force_per_sphere / (4.0 * e_star * std::sqrt(kRadius)), 2.0 / 3.0);
  ASSERT_GT(l.force_per_sphere, 0.0);
  EXPECT_NEAR(0.5 * (2.0 * kRadius - l.gap), delta, 1e-6 * delta);
}
