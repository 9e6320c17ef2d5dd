// The AVX-512 pair, wall and particle kernels (dem/simd/batch_kernels.hpp) against the scalar
// contact pass and integration: the same forces, torques, histories, energies, cracks and time
// steps to round-off. Hertz–Mindlin on a shaken pack between walls (one of them servo-driven) where
// contacts form, slide, break and rebuild, and on a pair whose contact plane turns fast enough for
// the rotation's exact rescaling branch; Li–Fjær on a bonded pack shaken until bonds fail in all
// three modes' neighbourhood, so unbonded, bonded and broken contacts, new contacts and failures
// (the scalar hand-back) all occur. Thread-count identity of the kernels:
// tests/dem/test_reproducibility.cpp (Hertz–Mindlin packs) and the Li–Fjær test below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>

#include "dem/engine/simulation.hpp"
#include "dem/simd/batch_kernels.hpp"
#include "dem_test_support.hpp"

using namespace grainwave::dem;
namespace gt = grainwave::dem::testing;

namespace {

// ~500 spheres of varied radii (slot runs that are not multiples of eight), damped and with
// friction, shaken hard enough that contacts slide and come and go.
Simulation shaken(bool vector_kernels) {
  gt::Pack p = gt::jittered_lattice(8, 1.95e-3, 0.95e-3, 1.0e-3, 0.05e-3, 23, 0.0);
  p.model.pair_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.wall_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.skin = 0.02e-3;
  Simulation sim(p.model, p.positions);
  sim.set_vector_kernels(vector_kernels);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 0.5);
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    sim.set_velocity(id, Vec3(g(rng), g(rng), g(rng)));
    sim.set_spin(id, 200.0 * Vec3(g(rng), g(rng), g(rng)));
  }
  sim.controls().local_damping = 0.1;
  sim.controls().track_energy = true;
  sim.set_wall_servo(Wall::z_max, 2e5, 0.5, 0.5);
  // A probe-like group with a prescribed velocity (the particle kernel's other branch).
  sim.prescribe_velocity(sim.define_group({3, 40, 41, 42, 200}), Vec3(0.02, -0.01, 0.03));
  return sim;
}

double max_norm(const Simulation& s, Vec3 (Simulation::*get)(int) const) {
  double m = 0.0;
  for (int id = 0; id < static_cast<int>(s.size()); ++id) m = std::max(m, (s.*get)(id).norm());
  return m;
}

double max_difference(const Simulation& a, const Simulation& b,
                      Vec3 (Simulation::*get)(int) const) {
  double m = 0.0;
  for (int id = 0; id < static_cast<int>(a.size()); ++id)
    m = std::max(m, ((a.*get)(id) - (b.*get)(id)).norm());
  return m;
}

}  // namespace

TEST(HertzMindlinBatch, MatchesTheScalarPassToRoundOff) {
  if (!batch_kernels_supported()) GTEST_SKIP() << "this CPU has no AVX-512 F/DQ/VL/BW";
  Simulation scalar = shaken(false), batch = shaken(true);
  ASSERT_FALSE(scalar.vector_kernels());
  // One force evaluation from the same state: the contact pass alone.
  scalar.evaluate_forces();
  batch.evaluate_forces();
  const double f_scale = max_norm(scalar, &Simulation::force);
  ASSERT_GT(f_scale, 0.0);
  EXPECT_LT(max_difference(scalar, batch, &Simulation::force), 1e-12 * f_scale);
  EXPECT_LT(max_difference(scalar, batch, &Simulation::torque),
            1e-12 * max_norm(scalar, &Simulation::torque));
  const std::vector<ContactInfo> cs = scalar.contacts(), cb = batch.contacts();
  ASSERT_EQ(cs.size(), cb.size());
  ASSERT_GT(cs.size(), 500u);
  int wall_contacts = 0;
  for (std::size_t c = 0; c < cs.size(); ++c) {
    ASSERT_EQ(cs[c].id_i, cb[c].id_i);
    ASSERT_EQ(cs[c].id_j, cb[c].id_j);
    wall_contacts += cs[c].id_j < 0;
    EXPECT_NEAR(cs[c].overlap, cb[c].overlap, 1e-12 * cs[c].overlap + 1e-20);
    EXPECT_LT((cs[c].force_on_j - cb[c].force_on_j).norm(), 1e-12 * f_scale);
    EXPECT_LT((cs[c].shear_force - cb[c].shear_force).norm(), 1e-12 * f_scale);
  }
  ASSERT_GT(wall_contacts, 50);  // the wall kernel is exercised too

  // 300 steps with automatic Δt (the stiffness variant), the energy budget and neighbour
  // rebuilds: both runs see the same contacts come and go, slide and dissipate.
  scalar.run(300);
  batch.run(300);
  EXPECT_GT(scalar.state().rebuilds, 1);
  EXPECT_EQ(scalar.state().rebuilds, batch.state().rebuilds);
  EXPECT_EQ(scalar.contact_count(), batch.contact_count());
  EXPECT_NEAR(scalar.timestep(), batch.timestep(), 1e-12 * scalar.timestep());
  EXPECT_LT(max_difference(scalar, batch, &Simulation::position), 1e-10 * 1e-3);  // of r
  EXPECT_LT(max_difference(scalar, batch, &Simulation::velocity),
            1e-9 * max_norm(scalar, &Simulation::velocity));
  EXPECT_LT(max_difference(scalar, batch, &Simulation::spin),
            1e-9 * max_norm(scalar, &Simulation::spin));
  const EnergyBudget &es = scalar.energy(), &eb = batch.energy();
  ASSERT_GT(es.friction, 0.0);  // contacts slid
  ASSERT_GT(es.viscous, 0.0);
  EXPECT_NEAR(eb.friction, es.friction, 1e-9 * es.friction);
  EXPECT_NEAR(eb.viscous, es.viscous, 1e-9 * es.viscous);
  EXPECT_NEAR(eb.elastic, es.elastic, 1e-9 * es.elastic);
  ASSERT_GT(es.damping, 0.0);  // the local damping worked
  EXPECT_NEAR(eb.damping, es.damping, 1e-9 * es.damping);
  EXPECT_NEAR(eb.kinetic, es.kinetic, 1e-9 * es.kinetic);
  EXPECT_NEAR(batch.velocity(41).x(), 0.02, 1e-15);  // the group kept its velocity
  // The walls: stresses (the servo's wall z_max moved) and their contacts.
  for (int w = 0; w < kWallCount; ++w) {
    const double sigma = scalar.wall_stress(static_cast<Wall>(w));
    ASSERT_GT(std::abs(sigma), 0.0) << "wall " << w;
    EXPECT_NEAR(batch.wall_stress(static_cast<Wall>(w)), sigma, 1e-9 * std::abs(sigma))
        << "wall " << w;
  }
  EXPECT_NE(scalar.state().wall_position[static_cast<int>(Wall::z_max)],
            shaken(false).state().wall_position[static_cast<int>(Wall::z_max)]);
  EXPECT_NEAR(batch.state().wall_position[static_cast<int>(Wall::z_max)],
              scalar.state().wall_position[static_cast<int>(Wall::z_max)], 1e-12 * 1e-3);
}

TEST(HertzMindlinBatch, FastTurningContactPlaneKeepsTheShearForceAsTheScalarPass) {
  if (!batch_kernels_supported()) GTEST_SKIP() << "this CPU has no AVX-512 F/DQ/VL/BW";
  // Two spheres pressed together and sheared (a stored shear force), then spun about the
  // normal so fast (twist 2e-3 rad per step) that rotate_with_contact's q departs from 1 by
  // more than 1e-8: the branch that rescales by the root, not the one Newton step.
  auto pair = [](bool vector_kernels) {
    Model m;
    m.radius = {1e-3, 0.8e-3};
    m.density = {2650.0, 2650.0};
    m.pair_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.5, 1.0}};
    m.wall_present.fill(false);
    m.box.lo = Vec3::Constant(-0.01);
    m.box.hi = Vec3::Constant(0.01);
    Simulation s(m, {Vec3(0, 0, 0), Vec3(1.79e-3, 0, 0)});
    s.set_vector_kernels(vector_kernels);
    s.controls().fixed_timestep = 1e-7;
    s.controls().track_energy = false;
    s.set_velocity(1, Vec3(0, 0.05, 0));
    s.run(5);
    // About the contact normal exactly: a pure twist, no sliding of the contact points.
    const Vec3 n = s.contacts().at(0).normal;
    s.set_spin(0, 2e4 * n);
    s.set_spin(1, 2e4 * n);
    return s;
  };
  Simulation scalar = pair(false), batch = pair(true);
  const double before = scalar.contacts().at(0).shear_force.norm();
  ASSERT_GT(before, 0.0);
  scalar.run(3);
  batch.run(3);
  const ContactInfo s = scalar.contacts().at(0), b = batch.contacts().at(0);
  EXPECT_GT(s.shear_force.norm(), 0.0);
  EXPECT_LT((s.force_on_j - b.force_on_j).norm(), 1e-12 * s.force_on_j.norm());
  EXPECT_LT((s.shear_force - b.shear_force).norm(), 1e-12 * s.shear_force.norm());
  // The shear force turned with the spin: it left the y axis.
  EXPECT_GT(std::abs(b.shear_force.z()), 1e-3 * b.shear_force.norm());
}

namespace {

// ~500 bonded spheres (Li–Fjær defaults), shaken: bonds fail, broken and unbonded contacts slide,
// new contacts form.
Simulation shaken_bonded(bool vector_kernels, bool freeze = false) {
  gt::Pack p = gt::jittered_lattice(8, 1.95e-3, 0.95e-3, 1.0e-3, 0.05e-3, 31, 0.0);
  LiFjaerLaw::Params law;
  law.freeze_plasticity = freeze;
  p.model.pair_law = LawChoice<LiFjaerLaw>{law};
  p.model.wall_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.skin = 0.02e-3;
  Simulation sim(p.model, p.positions);
  sim.set_vector_kernels(vector_kernels);
  sim.bond_touching_pairs(0.01e-3);
  std::mt19937_64 rng(13);
  std::normal_distribution<double> g(0.0, 0.3);
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    sim.set_velocity(id, Vec3(g(rng), g(rng), g(rng)));
    sim.set_spin(id, 300.0 * Vec3(g(rng), g(rng), g(rng)));
  }
  sim.controls().local_damping = 0.05;
  sim.controls().track_energy = true;
  sim.set_wall_servo(Wall::z_max, 5e5, 0.5, 0.5);
  return sim;
}

}  // namespace

TEST(LiFjaerBatch, MatchesTheScalarPassToRoundOffThroughBondFailures) {
  if (!batch_kernels_supported()) GTEST_SKIP() << "this CPU has no AVX-512 F/DQ/VL/BW";
  Simulation scalar = shaken_bonded(false), batch = shaken_bonded(true);
  scalar.evaluate_forces();
  batch.evaluate_forces();
  // Bonded at zero force: shake a little first so the single evaluation below has forces.
  scalar.run(20);
  batch.run(20);
  const double f_scale = max_norm(scalar, &Simulation::force);
  ASSERT_GT(f_scale, 0.0);
  EXPECT_LT(max_difference(scalar, batch, &Simulation::force), 1e-9 * f_scale);
  const std::vector<ContactInfo> cs = scalar.contacts(), cb = batch.contacts();
  ASSERT_EQ(cs.size(), cb.size());
  ASSERT_GT(cs.size(), 500u);

  scalar.run(400);
  batch.run(400);
  const CrackCounts ks = scalar.crack_log().counts(), kb = batch.crack_log().counts();
  ASSERT_GT(ks.total(), 20u) << "bonds must fail (the hand-back)";
  EXPECT_EQ(ks.tensile, kb.tensile);
  EXPECT_EQ(ks.compressive, kb.compressive);
  EXPECT_EQ(ks.shear, kb.shear);
  EXPECT_EQ(scalar.contact_count(), batch.contact_count());
  EXPECT_EQ(scalar.state().rebuilds, batch.state().rebuilds);
  EXPECT_NEAR(scalar.timestep(), batch.timestep(), 1e-9 * scalar.timestep());
  EXPECT_LT(max_difference(scalar, batch, &Simulation::position), 1e-9 * 1e-3);  // of r
  EXPECT_LT(max_difference(scalar, batch, &Simulation::velocity),
            1e-6 * max_norm(scalar, &Simulation::velocity));
  const EnergyBudget &es = scalar.energy(), &eb = batch.energy();
  ASSERT_GT(es.plastic, 0.0);
  ASSERT_GT(es.friction, 0.0);
  EXPECT_NEAR(eb.plastic, es.plastic, 1e-6 * es.plastic);
  EXPECT_NEAR(eb.friction, es.friction, 1e-6 * es.friction);
  EXPECT_NEAR(eb.bond_failure, es.bond_failure, 1e-6 * std::abs(es.bond_failure) + 1e-15);
  EXPECT_NEAR(eb.elastic, es.elastic, 1e-6 * es.elastic);
}

TEST(LiFjaerBatch, BitwiseTheSameForOneAndTwoThreadsAndFrozenPlasticityStaysFrozen) {
  if (!batch_kernels_supported()) GTEST_SKIP() << "this CPU has no AVX-512 F/DQ/VL/BW";
  Simulation one = shaken_bonded(true), two = shaken_bonded(true);
  one.set_threads(1);
  two.set_threads(2);
  one.run(300);
  two.run(300);
  EXPECT_GT(one.crack_log().size(), 0u);
  EXPECT_EQ(one.state_hash(), two.state_hash());

  // freeze_plasticity through the kernel: no plastic work at all.
  Simulation frozen = shaken_bonded(true, true);
  frozen.run(200);
  EXPECT_EQ(frozen.energy().plastic, 0.0);
}

TEST(PairKernels, TheEnvironmentChoosesAndABadValueIsRefusedWithTheAllowedValues) {
  auto made = [] {
    Model m;
    m.radius = {1e-3, 1e-3};
    m.density = {2650.0, 2650.0};
    m.box.lo = Vec3::Constant(-0.01);
    m.box.hi = Vec3::Constant(0.01);
    return Simulation(m, {Vec3(0, 0, 0), Vec3(3e-3, 0, 0)});
  };
  ::unsetenv("GRAINWAVE_PAIR_KERNELS");
  EXPECT_TRUE(made().vector_kernels());
  ::setenv("GRAINWAVE_PAIR_KERNELS", "scalar", 1);
  EXPECT_FALSE(made().vector_kernels());
  EXPECT_STREQ(pair_kernels_in_use(), "scalar");
  ::setenv("GRAINWAVE_PAIR_KERNELS", "vector", 1);
  EXPECT_TRUE(made().vector_kernels());
  EXPECT_STREQ(pair_kernels_in_use(), batch_kernels_supported() ? "avx512" : "scalar");
  ::setenv("GRAINWAVE_PAIR_KERNELS", "simd", 1);
  try {
    made();
    ADD_FAILURE() << "a bad GRAINWAVE_PAIR_KERNELS was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("GRAINWAVE_PAIR_KERNELS='simd'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("allowed values are vector, scalar"), std::string::npos);
  }
  ::unsetenv("GRAINWAVE_PAIR_KERNELS");
}
