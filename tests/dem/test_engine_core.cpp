// Engine mechanics: contact history across rebuilds, failures, groups, density scaling, output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/engine/simulation.hpp"
#include "dem/engine/vtu_output.hpp"
#include "dem_test_support.hpp"

using namespace grainwave::dem;
namespace gt = grainwave::dem::testing;

namespace {
Model pair_model() {
  Model m;
  m.radius = {1e-3, 1e-3, 1e-3};
  m.density.assign(3, 2650.0);
  m.box.lo = Vec3::Constant(-0.01);
  m.box.hi = Vec3::Constant(0.01);
  m.pair_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.5, 1.0}};
  return m;
}
}  // namespace

// A sheared contact keeps its history through forced rebuilds and spatial re-sorting, also when
// the storage order of its two particles flips.
TEST(ContactHistory, SurvivesRebuildAndReordering) {
  Model m = pair_model();
  // Ids 0 and 2 touch; id 1 is far away, so sorting may put 2 before 0.
  Simulation sim(m, {Vec3(0.001, 0, 0), Vec3(-0.008, -0.008, -0.008), Vec3(-0.000999, 0, 0)});
  sim.controls().fixed_timestep = 1e-8;
  sim.set_velocity(0, Vec3(0, 0.05, 0));
  for (int s = 0; s < 30; ++s) sim.step();
  for (int id = 0; id < 3; ++id) {
    sim.set_velocity(id, Vec3::Zero());
    sim.set_spin(id, Vec3::Zero());
  }
  sim.evaluate_forces();
  const ContactInfo before = sim.contacts().at(0);
  ASSERT_GT(before.shear_force.norm(), 0.0);
  for (int r = 0; r < 12; ++r) sim.rebuild_neighbours();  // includes a re-sort
  sim.evaluate_forces();
  const auto after = sim.contacts();
  ASSERT_EQ(after.size(), 1u);
  const Vec3 f_on_2 = after[0].id_j == 2 ? after[0].force_on_j : Vec3(-after[0].force_on_j);
  const Vec3 f_on_2_before = before.id_j == 2 ? before.force_on_j : Vec3(-before.force_on_j);
  EXPECT_LT((f_on_2 - f_on_2_before).norm(), 1e-12 * f_on_2.norm());
}

TEST(Failure, NonFiniteVelocityNamesParticleAndStep) {
  gt::Pack p = gt::jittered_lattice(3, 2e-3, 1e-3, 1e-3, 0.0, 1, 0.0);
  Simulation sim(p.model, p.positions);
  sim.run(5);
  sim.set_velocity(13, Vec3(std::nan(""), 0, 0));
  try {
    sim.step();
    FAIL();
  } catch (const SimulationFailure& f) {
    EXPECT_EQ(f.kind, SimulationFailure::Kind::non_finite);
    EXPECT_EQ(f.particle_id, 13);
    EXPECT_EQ(f.step, 5);
    EXPECT_NE(std::string(f.what()).find("step 5"), std::string::npos);
    EXPECT_NE(std::string(f.what()).find("particle id 13"), std::string::npos);
  }
}

TEST(Failure, ParticleThroughWallIsReported) {
  gt::Pack p = gt::jittered_lattice(2, 2e-3, 0.5e-3, 0.5e-3, 0.0, 1, 0.0);
  Simulation sim(p.model, p.positions);
  sim.controls().fixed_timestep = 1e-5;
  sim.set_velocity(3, Vec3(0, 0, -1000.0));  // 1 cm per step
  try {
    sim.step();
    FAIL();
  } catch (const SimulationFailure& f) {
    EXPECT_EQ(f.kind, SimulationFailure::Kind::escaped);
    EXPECT_EQ(f.particle_id, 3);
    EXPECT_NE(std::string(f.what()).find("escaped"), std::string::npos);
  }
}

TEST(Failure, TimeStepCollapseNamesParticleAndContact) {
  gt::Pack p = gt::jittered_lattice(3, 1.99e-3, 1e-3, 1e-3, 0.0, 1, 0.0);
  Simulation sim(p.model, p.positions);
  sim.controls().min_timestep = 1.0;  // any real step is a collapse
  try {
    sim.run(3);
    FAIL();
  } catch (const SimulationFailure& f) {
    EXPECT_EQ(f.kind, SimulationFailure::Kind::timestep_collapse);
    EXPECT_GE(f.particle_id, 0);
    EXPECT_GE(f.other_id, 0);
    EXPECT_NE(std::string(f.what()).find("time step collapse"), std::string::npos);
  }
}

// Critical step of docs/theory.md §6.3 for a single linear contact against a wall:
// K = k_n on the normal axis, Δt = safety sqrt(2 m / k_n) (or the rotational limit).
TEST(TimeStep, AutomaticStepFollowsContactStiffness) {
  Model m;
  m.radius = {1e-3};
  m.density = {2650.0};
  m.box.lo = Vec3(-0.01, -0.01, -0.000999);
  m.box.hi = Vec3::Constant(0.01);
  m.wall_law = LawChoice<LinearLaw>{{1e6, 0.0, 0.0, 1.0}};
  Simulation sim(m, {Vec3::Zero()});
  sim.step();  // stiffnesses of this step set the next Δt
  const double mass = sim.mass(0);
  EXPECT_NEAR(sim.timestep(), 0.5 * std::sqrt(2 * mass / 1e6), 1e-15);
}

TEST(Groups, PrescribedVelocityAndMeanVelocity) {
  gt::Pack p = gt::jittered_lattice(3, 2e-3, 0.99e-3, 0.99e-3, 0.0, 1, 0.0);
  Simulation sim(p.model, p.positions);
  const int g = sim.define_group({0, 1, 2});
  const Vec3 v(0, 0, 1e-3);
  sim.prescribe_velocity(g, v);
  const Vec3 x0 = sim.position(1);
  sim.run(10);
  EXPECT_EQ(sim.mean_velocity(g), v);
  EXPECT_NEAR((sim.position(1) - x0).z(), 1e-3 * sim.time(), 1e-15);
  sim.release_group(g);
  sim.run(5);
  EXPECT_THROW(sim.define_group({99}), std::invalid_argument);
}

// Density scaling gives stiff bodies more mass so that Δt = scaled_timestep is stable; switching it
// off restores the true masses.
TEST(DensityScaling, ScalesMassesAndRestoresThem) {
  gt::Pack p = gt::jittered_lattice(4, 1.99e-3, 1e-3, 1e-3, 0.0, 2, -0.005e-3);
  Simulation sim(p.model, p.positions);
  sim.step();
  const double dt_auto = sim.timestep();
  const double true_mass = sim.mass(5);
  sim.controls().density_scaling = true;
  sim.controls().scaled_timestep = 20 * dt_auto;
  sim.controls().local_damping = 0.7;
  sim.run(500);
  EXPECT_GT(sim.mass(5), 10 * true_mass);
  EXPECT_DOUBLE_EQ(sim.timestep(), 20 * dt_auto);
  EXPECT_LT(sim.kinetic_energy(), 1.0);  // stable
  sim.controls().density_scaling = false;
  sim.step();
  EXPECT_DOUBLE_EQ(sim.mass(5), true_mass);
}

TEST(Bonding, LawWithoutBondHookIsRefused) {
  gt::Pack p = gt::jittered_lattice(2, 2e-3, 1e-3, 1e-3, 0.0, 1, 0.0);
  Simulation sim(p.model, p.positions);
  EXPECT_THROW(sim.bond_touching_pairs(1e-6), std::logic_error);
}

TEST(Output, VtuAndPvdFilesDescribeParticlesAndContacts) {
  gt::Pack p = gt::jittered_lattice(3, 1.99e-3, 1e-3, 1e-3, 0.0, 1, 0.0);
  Simulation sim(p.model, p.positions);
  sim.run(3);
  const auto dir = std::filesystem::temp_directory_path() / "grainwave_vtu_test";
  std::filesystem::create_directories(dir);
  sim.write_particles_vtu(dir / "particles_0.vtu");
  sim.write_contacts_vtu(dir / "contacts_0.vtu");
  PvdSeries series(dir / "particles.pvd");
  series.add(sim.time(), "particles_0.vtu");
  auto read = [](const std::filesystem::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const std::string particles = read(dir / "particles_0.vtu");
  EXPECT_NE(particles.find("NumberOfPoints=\"27\""), std::string::npos);
  for (const char* name :
       {"radius_m", "velocity_m_per_s", "spin_rad_per_s", "force_N", "\"id\"", "bonds_intact",
        "bonds_broken", "contacts_unbonded", "contacts_wall", "contacts_load_bearing"})
    EXPECT_NE(particles.find(name), std::string::npos) << name;
  const std::string contacts = read(dir / "contacts_0.vtu");
  for (const char* name : {"normal_force_N", "shear_force_N", "overlap_m", "state"})
    EXPECT_NE(contacts.find("Name=\"" + std::string(name) + "\""), std::string::npos) << name;
  const auto cells = "NumberOfCells=\"" + std::to_string(sim.contacts().size()) + "\"";
  EXPECT_NE(contacts.find(cells), std::string::npos);
  EXPECT_NE(read(dir / "particles.pvd").find("file=\"particles_0.vtu\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Measurements, CoordinationCountsRattlers) {
  // Two touching spheres and one isolated: the isolated one is a rattler.
  Model m = pair_model();
  m.wall_present.fill(false);
  Simulation sim(m, {Vec3(0.000999, 0, 0), Vec3(0.005, 0.005, 0.005), Vec3(-0.000999, 0, 0)});
  sim.step();
  const Coordination z = sim.coordination(1);
  EXPECT_EQ(z.contacts, 1);
  EXPECT_EQ(z.rattlers, 1);
  EXPECT_DOUBLE_EQ(z.mean, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(z.mechanical, 1.0);
}
