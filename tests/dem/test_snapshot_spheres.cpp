// read_snapshot_spheres reads a snapshot without its model (grainwave export): a second reader
// of the snapshot layout, held here to what the engine itself restores.
#include <gtest/gtest.h>

#include "dem/engine/simulation.hpp"
#include "lab/genesis.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;

TEST(SnapshotSpheres, ReadsWhatTheEngineHoldsByIdWithThePlates) {
  Specimen s;
  for (int i = 0; i < 8; ++i) {
    s.position.emplace_back(0.5e-3 + 1e-3 * (i & 1), 0.5e-3 + 1e-3 * ((i >> 1) & 1),
                            0.5e-3 + 1e-3 * ((i >> 2) & 1));
    s.radius.push_back(0.5e-3 - 1e-6 * i);
  }
  Simulation sim = make_bonded_simulation(s, LawChoice<LiFjaerLaw>{}, LawChoice<HertzMindlinLaw>{},
                                          1e-9, nullptr);
  sim.set_threads(1);
  sim.set_wall_velocity(Wall::z_max, -0.01);
  sim.run(200);  // moved, with contacts and histories of both laws before the plates
  const SnapshotSpheres read = read_snapshot_spheres(sim.snapshot());
  ASSERT_EQ(read.position.size(), 8u);
  for (int id = 0; id < 8; ++id) {
    EXPECT_EQ(read.position[id], sim.position(id)) << id;
    EXPECT_EQ(read.velocity[id], sim.velocity(id)) << id;
    EXPECT_EQ(read.spin[id], sim.spin(id)) << id;
    EXPECT_EQ(read.radius[id], s.radius[id]) << id;
    EXPECT_EQ(read.mass[id], sim.mass(id)) << id;
  }
  EXPECT_EQ(read.box.lo, sim.wall_box().lo);
  EXPECT_EQ(read.box.hi, sim.wall_box().hi);
  EXPECT_EQ(read.step, sim.step_count());
  EXPECT_EQ(read.time, sim.time());
  EXPECT_FALSE(read.masses_scaled);
}
