// The vector pair, wall and particle kernels (dem/simd/batch_kernels.hpp) against the scalar
// contact pass and integration, on every vector kit the CPU has: the same forces, torques,
// histories, energies, cracks and time steps, bit for bit. Hertz–Mindlin on a shaken pack between
// walls (one of them servo-driven) where contacts form, slide, break and rebuild, and on a pair
// whose contact plane turns fast enough for the rotation's exact rescaling branch; Li–Fjær on a
// bonded pack shaken until bonds fail in all three modes' neighbourhood, so unbonded, bonded and
// broken contacts, new contacts and failures (the scalar hand-back) all occur. Thread-count
// identity of the kernels: tests/dem/test_reproducibility.cpp (Hertz–Mindlin packs) and the Li–Fjær
// test below.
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
Simulation shaken(KernelIsa kernels) {
  gt::Pack p = gt::jittered_lattice(8, 1.95e-3, 0.95e-3, 1.0e-3, 0.05e-3, 23, 0.0);
  p.model.pair_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.wall_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.skin = 0.02e-3;
  Simulation sim(p.model, p.positions);
  sim.set_kernel_isa(kernels);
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

}  // namespace

// The vector kits this CPU runs.
std::vector<KernelIsa> vector_kits() {
  std::vector<KernelIsa> kits;
  for (KernelIsa isa : {KernelIsa::avx2, KernelIsa::avx512})
    if (kernel_isa_supported(isa)) kits.push_back(isa);
  return kits;
}

TEST(HertzMindlinLanes, EveryVectorKitGivesTheScalarPassBitForBit) {
  if (vector_kits().empty()) GTEST_SKIP() << "this CPU has neither AVX2 nor AVX-512";
  Simulation scalar = shaken(KernelIsa::scalar);
  scalar.evaluate_forces();  // one force evaluation from the same state: the contact pass alone
  const std::vector<ContactInfo> cs = scalar.contacts();
  ASSERT_GT(cs.size(), 500u);
  int wall_contacts = 0;
  for (const ContactInfo& c : cs) wall_contacts += c.id_j < 0;
  ASSERT_GT(wall_contacts, 50);  // the wall pass is exercised too
  for (KernelIsa isa : vector_kits()) {
    SCOPED_TRACE(kernel_isa_name(isa));
    Simulation lanes = shaken(isa);
    lanes.evaluate_forces();
    for (int id = 0; id < static_cast<int>(scalar.size()); ++id) {
      ASSERT_EQ(scalar.force(id), lanes.force(id)) << "particle " << id;
      ASSERT_EQ(scalar.torque(id), lanes.torque(id)) << "particle " << id;
    }
    const std::vector<ContactInfo> cl = lanes.contacts();
    ASSERT_EQ(cs.size(), cl.size());
    for (std::size_t c = 0; c < cs.size(); ++c) {
      ASSERT_EQ(cs[c].id_i, cl[c].id_i);
      ASSERT_EQ(cs[c].id_j, cl[c].id_j);
      ASSERT_EQ(cs[c].overlap, cl[c].overlap) << "contact " << c;
      ASSERT_EQ(cs[c].force_on_j, cl[c].force_on_j) << "contact " << c;
      ASSERT_EQ(cs[c].shear_force, cl[c].shear_force) << "contact " << c;
    }
    EXPECT_EQ(scalar.energy().elastic, lanes.energy().elastic);
  }
}

TEST(HertzMindlinLanes, EveryVectorKitRunsBitForBitAsTheScalarStep) {
  if (vector_kits().empty()) GTEST_SKIP() << "this CPU has neither AVX2 nor AVX-512";
  // 300 steps with automatic Δt (the stiffness variant), the energy budget, neighbour rebuilds,
  // a servo wall and a prescribed group: contacts come and go, slide and dissipate. AVX-512 also
  // runs its particle kernel; every path ends in the scalar path's state to the bit.
  Simulation scalar = shaken(KernelIsa::scalar);
  scalar.run(300);
  EXPECT_GT(scalar.state().rebuilds, 1);
  const EnergyBudget& es = scalar.energy();
  ASSERT_GT(es.friction, 0.0);  // contacts slid
  ASSERT_GT(es.viscous, 0.0);
  ASSERT_GT(es.damping, 0.0);  // the local damping worked
  for (int w = 0; w < kWallCount; ++w)
    ASSERT_GT(std::abs(scalar.wall_stress(static_cast<Wall>(w))), 0.0) << "wall " << w;
  EXPECT_NE(scalar.state().wall_position[static_cast<int>(Wall::z_max)],
            shaken(KernelIsa::scalar).state().wall_position[static_cast<int>(Wall::z_max)]);
  for (KernelIsa isa : vector_kits()) {
    SCOPED_TRACE(kernel_isa_name(isa));
    Simulation lanes = shaken(isa);
    lanes.run(300);
    EXPECT_EQ(scalar.state_hash(), lanes.state_hash());
    const EnergyBudget& el = lanes.energy();
    EXPECT_EQ(es.friction, el.friction);
    EXPECT_EQ(es.viscous, el.viscous);
    EXPECT_EQ(es.elastic, el.elastic);
    EXPECT_EQ(es.damping, el.damping);
    EXPECT_EQ(es.kinetic, el.kinetic);
    EXPECT_EQ(lanes.velocity(41).x(), 0.02);  // the group kept its velocity
  }
}

TEST(HertzMindlinLanes, FastTurningContactPlaneKeepsTheShearForceAsTheScalarPass) {
  if (vector_kits().empty()) GTEST_SKIP() << "this CPU has neither AVX2 nor AVX-512";
  // Two spheres pressed together and sheared (a stored shear force), then spun about the
  // normal so fast (twist 2e-3 rad per step) that rotate_with_contact's q departs from 1 by
  // more than 1e-8: the branch that rescales by the root, not the one Newton step.
  auto pair = [](KernelIsa kernels) {
    Model m;
    m.radius = {1e-3, 0.8e-3};
    m.density = {2650.0, 2650.0};
    m.pair_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.5, 1.0}};
    m.wall_present.fill(false);
    m.box.lo = Vec3::Constant(-0.01);
    m.box.hi = Vec3::Constant(0.01);
    Simulation s(m, {Vec3(0, 0, 0), Vec3(1.79e-3, 0, 0)});
    s.set_kernel_isa(kernels);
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
  Simulation scalar = pair(KernelIsa::scalar);
  const double before = scalar.contacts().at(0).shear_force.norm();
  ASSERT_GT(before, 0.0);
  scalar.run(3);
  const ContactInfo s = scalar.contacts().at(0);
  EXPECT_GT(s.shear_force.norm(), 0.0);
  // The shear force turned with the spin: it left the y axis.
  EXPECT_GT(std::abs(s.shear_force.z()), 1e-3 * s.shear_force.norm());
  for (KernelIsa isa : vector_kits()) {
    SCOPED_TRACE(kernel_isa_name(isa));
    Simulation lanes = pair(isa);
    lanes.run(3);
    const ContactInfo b = lanes.contacts().at(0);
    EXPECT_EQ(s.force_on_j, b.force_on_j);
    EXPECT_EQ(s.shear_force, b.shear_force);
  }
}

namespace {

// ~500 bonded spheres (Li–Fjær defaults), shaken: bonds fail, broken and unbonded contacts slide,
// new contacts form.
Simulation shaken_bonded(KernelIsa kernels, bool freeze = false) {
  gt::Pack p = gt::jittered_lattice(8, 1.95e-3, 0.95e-3, 1.0e-3, 0.05e-3, 31, 0.0);
  LiFjaerLaw::Params law;
  law.freeze_plasticity = freeze;
  p.model.pair_law = LawChoice<LiFjaerLaw>{law};
  p.model.wall_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.skin = 0.02e-3;
  Simulation sim(p.model, p.positions);
  sim.set_kernel_isa(kernels);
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

TEST(LiFjaerLanes, EveryVectorKitGivesTheScalarPassBitForBitThroughBondFailures) {
  if (vector_kits().empty()) GTEST_SKIP() << "this CPU has neither AVX2 nor AVX-512";
  // Bonded at zero force: shaken a little first, so that one evaluation has forces.
  Simulation scalar = shaken_bonded(KernelIsa::scalar);
  scalar.run(20);
  scalar.evaluate_forces();
  const std::vector<ContactInfo> cs = scalar.contacts();
  ASSERT_GT(cs.size(), 500u);
  // Then 400 steps more: bonds fail, broken and unbonded contacts slide.
  scalar.run(400);
  const CrackCounts ks = scalar.crack_log().counts();
  ASSERT_GT(ks.total(), 20u) << "bonds must fail (the hand-back)";
  ASSERT_GT(scalar.energy().plastic, 0.0);
  ASSERT_GT(scalar.energy().friction, 0.0);
  for (KernelIsa isa : vector_kits()) {
    SCOPED_TRACE(kernel_isa_name(isa));
    Simulation lanes = shaken_bonded(isa);
    lanes.run(20);
    lanes.evaluate_forces();
    const std::vector<ContactInfo> cl = lanes.contacts();
    ASSERT_EQ(cs.size(), cl.size());
    for (std::size_t c = 0; c < cs.size(); ++c) {
      ASSERT_EQ(cs[c].force_on_j, cl[c].force_on_j) << "contact " << c;
      ASSERT_EQ(cs[c].shear_force, cl[c].shear_force) << "contact " << c;
    }
    lanes.run(400);
    const CrackCounts kl = lanes.crack_log().counts();
    EXPECT_EQ(ks.tensile, kl.tensile);
    EXPECT_EQ(ks.compressive, kl.compressive);
    EXPECT_EQ(ks.shear, kl.shear);
    EXPECT_EQ(scalar.state_hash(), lanes.state_hash());
    EXPECT_EQ(scalar.energy().bond_failure, lanes.energy().bond_failure);
    EXPECT_EQ(scalar.energy().plastic, lanes.energy().plastic);
  }
}

TEST(LiFjaerLanes, BitwiseTheSameForOneAndTwoThreadsAndFrozenPlasticityStaysFrozen) {
  if (vector_kits().empty()) GTEST_SKIP() << "this CPU has neither AVX2 nor AVX-512";
  Simulation one = shaken_bonded(best_kernel_isa()), two = shaken_bonded(best_kernel_isa());
  one.set_threads(1);
  two.set_threads(2);
  one.run(300);
  two.run(300);
  EXPECT_GT(one.crack_log().size(), 0u);
  EXPECT_EQ(one.state_hash(), two.state_hash());

  // freeze_plasticity through the lane pass: no plastic work at all.
  Simulation frozen = shaken_bonded(best_kernel_isa(), true);
  frozen.run(200);
  EXPECT_EQ(frozen.energy().plastic, 0.0);
}

// The probes freeze plasticity through the control, the Model unchanged: the same run as with
// the law's own parameter.
TEST(LiFjaerLanes, TheFreezeControlActsAsTheFreezeParameter) {
  Simulation by_parameter = shaken_bonded(best_kernel_isa(), true);
  Simulation by_control = shaken_bonded(best_kernel_isa(), false);
  ASSERT_TRUE(by_control.plasticity_can_freeze());
  const std::uint64_t model_hash = by_control.model().hash();
  by_control.controls().freeze_plasticity = true;
  by_parameter.run(200);
  by_control.run(200);
  EXPECT_EQ(by_control.energy().plastic, 0.0);
  ASSERT_GT(by_parameter.energy().friction, 0.0);
  EXPECT_EQ(by_parameter.energy().friction, by_control.energy().friction);
  EXPECT_EQ(by_parameter.crack_log().size(), by_control.crack_log().size());
  for (int id = 0; id < static_cast<int>(by_control.size()); ++id) {
    ASSERT_EQ(by_parameter.position(id), by_control.position(id)) << "particle " << id;
    ASSERT_EQ(by_parameter.velocity(id), by_control.velocity(id)) << "particle " << id;
  }
  EXPECT_EQ(by_control.model().hash(), model_hash);
  // Without plasticity to freeze the control is moot, and the probes say so.
  Simulation hertz = shaken(KernelIsa::scalar);
  EXPECT_FALSE(hertz.plasticity_can_freeze());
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
  EXPECT_STREQ(pair_kernels_in_use(), kernel_isa_name(best_kernel_isa()));
  if (kernel_isa_supported(KernelIsa::avx2)) {
    ::setenv("GRAINWAVE_PAIR_KERNELS", "avx2", 1);
    EXPECT_EQ(made().kernel_isa(), KernelIsa::avx2);
    EXPECT_STREQ(pair_kernels_in_use(), "avx2");
  }
  ::setenv("GRAINWAVE_PAIR_KERNELS", "simd", 1);
  try {
    made();
    ADD_FAILURE() << "a bad GRAINWAVE_PAIR_KERNELS was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("GRAINWAVE_PAIR_KERNELS='simd'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("allowed values are vector, scalar, avx2, avx512"),
              std::string::npos);
  }
  ::unsetenv("GRAINWAVE_PAIR_KERNELS");
}
