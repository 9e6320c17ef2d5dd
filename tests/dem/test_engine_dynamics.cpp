// Whole-engine verification: energy conservation without damping (docs/theory.md §7.4 (j)) and the
// stress servo of docs/theory.md §6.4 / §7.4 (k).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "dem/engine/simulation.hpp"
#include "dem_test_support.hpp"

using namespace grainwave::dem;
namespace gt = grainwave::dem::testing;

namespace {

// 27 pre-compressed spheres between six walls on linear springs (no-slip tangential springs),
// no damping, Δt at 0.2 of the critical step, with random velocities (and spins).
Simulation shaken_springs(bool spins) {
  gt::Pack p = gt::jittered_lattice(3, 1.99e-3, 1e-3, 1e-3, 0.0, 1, -0.01e-3);
  p.model.pair_law = LawChoice<LinearLaw>{{2e5, 1e5, 10.0, 1.0}};
  p.model.wall_law = LawChoice<LinearLaw>{{2e5, 0.0, 0.0, 1.0}};
  p.model.skin = 0.2e-3;
  Simulation sim(p.model, p.positions);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1e-3);
  for (int id = 0; id < 27; ++id) {
    sim.set_velocity(id, Vec3(g(rng), g(rng), g(rng)));
    if (spins) sim.set_spin(id, Vec3(g(rng), g(rng), g(rng)) / 1e-3);
  }
  sim.controls().timestep_safety = 0.2;
  return sim;
}

}  // namespace

// The shaken springs: the windowed mean of the total energy does not drift
// (< 1e-4 relative over 1e5 steps) while the on-step value fluctuates.
TEST(EnergyBudget, UndampedRunHasNoSecularDrift) {
  Simulation sim = shaken_springs(true);
  const int steps = 100000, window = 5000;
  double first = 0.0, last = 0.0, lo = 1e300, hi = -1e300;
  for (int s = 0; s < steps; ++s) {
    sim.step();
    const EnergyBudget& e = sim.energy();
    const double total = e.kinetic + e.elastic;
    lo = std::min(lo, total);
    hi = std::max(hi, total);
    if (s < window) first += total / window;
    if (s >= steps - window) last += total / window;
  }
  EXPECT_GT(sim.contact_count(), 27);  // the springs are loaded throughout
  EXPECT_EQ(sim.energy().friction, 0.0);
  EXPECT_LT(std::abs(last - first) / first, 1e-4) << "first " << first << " last " << last;
  EXPECT_GT(hi - lo, 0.0);  // the on-step value does fluctuate (the test can fail)
}

// Density scaling changes masses at the bodies' velocities, which changes the kinetic energy
// without work: EnergyBudget::mass_scaling books it, so kinetic + elastic − mass_scaling carries
// on across the switch back to the true masses (the kinetic energy then falls by ~3/4). The
// booking takes the change at v_{n−½}, the budget's kinetic energy is on-step, so a part of order
// Δt ω of the booked energy is left (1.8 % here); unbooked, the whole change (~160 times the
// step-to-step wobble of the on-step energy) would be.
TEST(EnergyBudget, DensityScalingMassChangesAreBooked) {
  Simulation sim = shaken_springs(false);
  const double true_dt = sim.timestep();
  sim.controls().density_scaling = true;
  sim.controls().scaled_timestep = 2.0 * true_dt;  // masses ~4× the true ones
  auto total = [&] {
    const EnergyBudget& e = sim.energy();
    return e.kinetic + e.elastic - e.mass_scaling;
  };
  sim.run(2000);
  double wobble = 0.0, previous = total();
  for (int s = 0; s < 200; ++s) {
    sim.step();
    wobble = std::max(wobble, std::abs(total() - previous));
    previous = total();
  }
  const double booked_before = sim.energy().mass_scaling, kinetic_before = sim.energy().kinetic;
  const double before = total();
  sim.controls().density_scaling = false;
  sim.step();
  const double booked = sim.energy().mass_scaling - booked_before;
  EXPECT_LT(booked, -0.5 * kinetic_before);    // the switch took most of the kinetic energy
  EXPECT_GT(std::abs(booked), 20.0 * wobble);  // a change far beyond the wobble: the test can fail
  EXPECT_LT(std::abs(total() - before), 0.05 * std::abs(booked))
      << "before " << before << " after " << total() << " booked " << booked << " wobble "
      << wobble;
}

// Servo walls bring a small packed box to the target stress and hold it there.
TEST(Servo, PackedBoxReachesTargetWithoutSustainedOscillation) {
  // Nearly touching spheres (overlaps and gaps of a few µm): 0.1 MPa is a few µm of strain away.
  gt::Pack p = gt::jittered_lattice(6, 2.0e-3, 0.998e-3, 1.002e-3, 0.5e-6, 3, 0.0);
  HertzMindlinLaw::Params hm{10e9, 0.2, 0.3, 0.5};
  p.model.pair_law = LawChoice<HertzMindlinLaw>{hm};
  p.model.wall_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.0, 0.5}};
  Simulation sim(p.model, p.positions);
  sim.controls().local_damping = 0.7;
  const double target = 1e5;
  for (int w = 0; w < kWallCount; ++w) sim.set_wall_servo(static_cast<Wall>(w), target, 0.5, 0.05);
  int settled_at = -1;
  for (int s = 0; s < 20000 && settled_at < 0; ++s) {
    sim.step();
    bool all = true;
    for (int w = 0; w < kWallCount; ++w)
      all = all && std::abs(sim.wall_stress(static_cast<Wall>(w)) / target - 1) < 0.01;
    if (all && sim.unbalanced_force_ratio() < 0.05) settled_at = s;
  }
  ASSERT_GE(settled_at, 0) << "stresses " << sim.wall_stresses().transpose();
  // Held within 1 % for the following steps, with no growing or sustained swing.
  double worst = 0.0;
  for (int s = 0; s < 3000; ++s) {
    sim.step();
    for (int w = 0; w < kWallCount; ++w)
      worst = std::max(worst, std::abs(sim.wall_stress(static_cast<Wall>(w)) / target - 1));
  }
  EXPECT_LT(worst, 0.01);
  // The velocity cap caps.
  for (int w = 0; w < kWallCount; ++w)
    EXPECT_LE(std::abs(sim.wall_control(static_cast<Wall>(w)).velocity), 0.05);
  const Vec3 strain = sim.wall_strain();
  EXPECT_GT(strain.minCoeff(), 0.0);  // compressed: compression-positive strain
  // Love–Weber stress of the assembly agrees with the wall stresses at equilibrium.
  const Eigen::Matrix3d lw = sim.love_weber_stress();
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(lw(a, a) / target, 1.0, 0.03);
}

// With the cap small the wall speed never exceeds it, even far from the target.
TEST(Servo, VelocityCapCaps) {
  gt::Pack p = gt::jittered_lattice(3, 2.0e-3, 1.0e-3, 1.0e-3, 0.0, 3, 0.5e-3);
  Simulation sim(p.model, p.positions);
  sim.set_wall_servo(Wall::z_max, 1e6, 0.5, 1e-3);
  for (int s = 0; s < 100; ++s) sim.step();
  EXPECT_DOUBLE_EQ(sim.wall_control(Wall::z_max).velocity, -1e-3);  // inward at the cap
}
