// Determinism for any thread count, snapshot round trips, refusal of bad snapshots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "dem/engine/simulation.hpp"
#include "dem_test_support.hpp"

using namespace grainwave::dem;
namespace gt = grainwave::dem::testing;

namespace {

// ~1000 spheres, shaken: contacts form and break, neighbour lists rebuild and re-sort.
Simulation shaken_pack(int threads, int side = 10) {
  gt::Pack p = gt::jittered_lattice(side, 1.98e-3, 0.9e-3, 1.0e-3, 0.05e-3, 11, 0.0);
  p.model.pair_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.wall_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.skin = 0.02e-3;
  Simulation sim(p.model, p.positions);
  sim.set_threads(threads);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.5);
  for (int id = 0; id < static_cast<int>(sim.size()); ++id)
    sim.set_velocity(id, Vec3(g(rng), g(rng), g(rng)));
  sim.controls().local_damping = 0.1;
  sim.set_wall_servo(Wall::z_max, 2e5, 0.5, 0.5);
  return sim;
}

}  // namespace

// Any team size: the threads' blocks differ (and move with their measured times), and energies,
// motion and the whole state are still the one-thread run's.
TEST(Determinism, AnyThreadCountGivesTheOneThreadStateWithEnergies) {
  Simulation one = shaken_pack(1);
  one.controls().track_energy = true;
  one.run(150);
  EXPECT_GT(one.energy().kinetic, 0.0);
  for (int threads : {2, 3, 4}) {
    Simulation many = shaken_pack(threads);
    many.controls().track_energy = true;
    many.run(150);
    EXPECT_EQ(many.state_hash(), one.state_hash()) << threads << " threads";
    EXPECT_EQ(many.energy().kinetic, one.energy().kinetic) << threads << " threads";
    EXPECT_EQ(many.energy().damping, one.energy().damping) << threads << " threads";
  }
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalStateHashes) {
  Simulation a = shaken_pack(1), b = shaken_pack(2);
  a.run(200);
  b.run(200);
  EXPECT_EQ(a.size(), 1000u);
  EXPECT_GT(a.state().rebuilds, 2);
  EXPECT_GT(a.contact_count(), 100);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.energy().friction, b.energy().friction);
  // And the hash does see a difference.
  b.set_velocity(17, b.velocity(17) + Vec3(1e-12, 0, 0));
  EXPECT_NE(a.state_hash(), b.state_hash());
}

// The team governor tries a smaller team now and then (dem/engine/team_governor.hpp): the steps of
// its trials, and the move of the split between teams, leave the state the one-thread run's.
TEST(Determinism, TeamTrialsLeaveTheOneThreadState) {
  Simulation one = shaken_pack(1), two = shaken_pack(2);
  one.set_adaptive_team(false);
  long steps = 0;
  while (two.team_governor().trials() < 2 && steps < 20000) {
    two.run(100);
    steps += 100;
  }
  ASSERT_GE(two.team_governor().trials(), 2) << steps << " steps";
  one.run(steps);
  EXPECT_EQ(two.state_hash(), one.state_hash()) << steps << " steps";
}

TEST(Snapshot, InMemoryRoundTripContinuesBitwise) {
  Simulation sim = shaken_pack(2, 6);
  sim.run(100);
  const Snapshot snap = sim.snapshot();
  const std::uint64_t at_snapshot = sim.state_hash();
  sim.run(150);
  const std::uint64_t reference = sim.state_hash();
  sim.restore(snap);
  EXPECT_EQ(sim.state_hash(), at_snapshot);
  sim.run(150);
  EXPECT_EQ(sim.state_hash(), reference);
}

TEST(Snapshot, FileRoundTripIntoFreshSimulationContinuesBitwise) {
  const auto file = std::filesystem::temp_directory_path() / "grainwave_test_snapshot.bin";
  Simulation sim = shaken_pack(1, 6);
  sim.run(120);
  sim.save_snapshot(file);
  sim.run(100);
  Simulation other = shaken_pack(2, 6);  // same model, other state
  other.load_snapshot(file);
  other.run(100);
  EXPECT_EQ(other.state_hash(), sim.state_hash());
  std::filesystem::remove(file);
}

TEST(Snapshot, CorruptTruncatedOrForeignSnapshotsAreRefused) {
  Simulation sim = shaken_pack(1, 6);
  sim.run(10);
  Snapshot snap = sim.snapshot();
  auto expect_refused = [&](Snapshot s, const std::string& words) {
    try {
      sim.restore(s);
      FAIL() << "accepted: " << words;
    } catch (const SnapshotError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  Snapshot flipped = snap;
  flipped.bytes[flipped.bytes.size() / 2] ^= 0x10;
  expect_refused(flipped, "checksum");
  Snapshot cut = snap;
  cut.bytes.resize(cut.bytes.size() - 100);
  expect_refused(cut, "truncated");
  Snapshot junk;
  junk.bytes.assign(200, 'x');
  expect_refused(junk, "not a grainwave snapshot");
  Snapshot version = snap;
  version.bytes[18] = 99;  // the format version follows the magic
  expect_refused(version, "format version 99");
  // Another model: one radius differs.
  gt::Pack p = gt::jittered_lattice(6, 1.98e-3, 0.9e-3, 1.0e-3, 0.05e-3, 11, 0.0);
  p.model.pair_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.wall_law = LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}};
  p.model.skin = 0.02e-3;
  p.model.radius[3] *= 1.001;
  Simulation foreign(p.model, p.positions);
  try {
    foreign.restore(snap);
    FAIL();
  } catch (const SnapshotError& e) {
    EXPECT_NE(std::string(e.what()).find("another model"), std::string::npos);
  }
  // A refused snapshot leaves the simulation untouched.
  const auto before = sim.state_hash();
  expect_refused(flipped, "checksum");
  EXPECT_EQ(sim.state_hash(), before);
}
