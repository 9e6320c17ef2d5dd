// The crack log: bond failures of the Li–Fjær law (eq 9) recorded with time, step, mode, position,
// pair and stresses; counts by mode; the VTU file of the cracks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "dem/engine/crack_log.hpp"
#include "dem/engine/simulation.hpp"
#include "dem/laws/li_fjaer_law.hpp"

namespace {

using grainwave::dem::BondFailure;
using grainwave::dem::ContactKinematics;
using grainwave::dem::ContactResponse;
using grainwave::dem::Crack;
using grainwave::dem::CrackLog;
using grainwave::dem::LiFjaerLaw;
using grainwave::dem::Vec3;

constexpr double kRadius = 0.5e-3;

ContactKinematics kinematics(double overlap, double d_overlap, double d_shear = 0.0) {
  ContactKinematics k{};
  k.normal = Vec3::UnitZ();
  k.overlap = overlap;
  k.overlap_increment = d_overlap;
  k.shear_increment = d_shear * Vec3::UnitX();
  k.bend_increment = Vec3::Zero();
  k.radius_i = kRadius;
  k.radius_j = kRadius;
  return k;
}

// Drives a fresh bond (made at 5 µm overlap) with constant increments until it fails; returns
// the response of the failing step.
ContactResponse break_bond(double d_overlap, double d_shear) {
  const LiFjaerLaw::Params p;
  LiFjaerLaw::History h;
  double u = 5e-6;
  LiFjaerLaw::bond(h, kinematics(u, 0.0));
  for (int s = 0; s < 100000; ++s) {
    u += d_overlap;
    const ContactResponse out = LiFjaerLaw::compute(kinematics(u, d_overlap, d_shear), p, h);
    if (out.failure != BondFailure::none) return out;
  }
  return {};
}

}  // namespace

// Eq (9): one bond broken in each mode by the law, recorded from its response, counted by mode.
TEST(LiFjaerCrackLog, RecordsEachFailureModeOfTheLawWithItsStresses) {
  const LiFjaerLaw::Params p;
  const double area = std::numbers::pi * kRadius * kRadius;
  CrackLog log;
  const ContactResponse tensile = break_bond(-1e-8, 0.0);
  const ContactResponse compressive = break_bond(1e-8, 0.0);
  const ContactResponse shear = break_bond(0.0, 1e-8);
  ASSERT_EQ(tensile.failure, BondFailure::tensile);
  ASSERT_EQ(compressive.failure, BondFailure::compressive);
  ASSERT_EQ(shear.failure, BondFailure::shear);
  log.record(1e-3, 10, 4, 7, Vec3(1, 2, 3), Vec3::UnitZ(), kRadius, tensile);
  log.record(2e-3, 20, 1, 9, Vec3(4, 5, 6), Vec3::UnitZ(), kRadius, compressive);
  log.record(3e-3, 30, 2, 3, Vec3(7, 8, 9), Vec3::UnitZ(), kRadius, shear);
  log.record(4e-3, 40, 5, 6, Vec3::Zero(), Vec3::UnitZ(), kRadius, ContactResponse{});  // none

  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log.counts().tensile, 1u);
  EXPECT_EQ(log.counts().compressive, 1u);
  EXPECT_EQ(log.counts().shear, 1u);
  EXPECT_EQ(log.counts().total(), 3u);

  const Crack& t = log.cracks()[0];
  EXPECT_EQ(t.mode, BondFailure::tensile);
  EXPECT_EQ(t.step, 10);
  EXPECT_EQ(t.time, 1e-3);
  EXPECT_EQ(t.particle_i, 4u);
  EXPECT_EQ(t.particle_j, 7u);
  EXPECT_EQ(t.position, Vec3(1, 2, 3));
  EXPECT_LE(t.normal_stress, -p.s_t);
  const double k_b = p.E_b * area / (2 * kRadius);
  EXPECT_GT(t.normal_stress, -p.s_t - k_b * 1e-8 / area);  // within one step of the threshold
  EXPECT_GE(log.cracks()[1].normal_stress, p.s_c);
  const Crack& s = log.cracks()[2];
  EXPECT_GE(s.shear_stress, p.C + p.f_b * s.normal_stress);
  EXPECT_STREQ(grainwave::dem::failure_mode_name(s.mode), "shear");
}

// Logs merged from threads in any order become one order with sort(); clear() empties counts.
TEST(LiFjaerCrackLog, AppendSortAndClear) {
  CrackLog a, b;
  a.record(Crack{0.0, 5, BondFailure::shear, Vec3::Zero(), Vec3::UnitX(), 3, 4, 1e-3, 1.0, 2.0});
  b.record(Crack{0.0, 2, BondFailure::tensile, Vec3::Zero(), Vec3::UnitX(), 8, 9, 1e-3, -5.0, 0.0});
  b.record(Crack{0.0, 5, BondFailure::shear, Vec3::Zero(), Vec3::UnitX(), 1, 2, 1e-3, 1.0, 2.0});
  a.append(b);
  a.sort();
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a.cracks()[0].step, 2);
  EXPECT_EQ(a.cracks()[1].particle_i, 1u);
  EXPECT_EQ(a.cracks()[2].particle_i, 3u);
  EXPECT_EQ(a.counts().shear, 2u);
  EXPECT_EQ(a.counts().tensile, 1u);
  a.clear();
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(a.counts().total(), 0u);
}

// The VTU file: an UnstructuredGrid of vertices, one per crack, with the crack data as point data.
TEST(LiFjaerCrackLog, WritesCracksAsVtuVertices) {
  CrackLog log;
  log.record(Crack{1.5e-3, 12, BondFailure::compressive, Vec3(0.1, 0.2, 0.3), Vec3::UnitZ(), 17, 23,
                   4e-4, 1.2e8, 3e6});
  log.record(Crack{2.5e-3, 13, BondFailure::tensile, Vec3(0.4, 0.5, 0.6), Vec3::UnitY(), 2, 5, 5e-4,
                   -5.1e6, 0.0});
  const std::string path =
      (std::filesystem::temp_directory_path() / "grainwave_test_cracks.vtu").string();
  grainwave::dem::write_cracks_vtu(log, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string vtu = text.str();
  EXPECT_NE(vtu.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(vtu.find("NumberOfPoints=\"2\" NumberOfCells=\"2\""), std::string::npos);
  for (const char* array : {"\"mode\"", "\"step\"", "\"time\"", "\"particle_i\"", "\"particle_j\"",
                            "\"normal_stress\"", "\"shear_stress\"", "\"radius\"", "\"normal\"",
                            "\"connectivity\"", "\"offsets\"", "\"types\""}) {
    EXPECT_NE(vtu.find(array), std::string::npos) << array;
  }
  EXPECT_NE(vtu.find("0.10000000000000001 0.20000000000000001 0.29999999999999999"),
            std::string::npos);
  EXPECT_NE(vtu.find("120000000"), std::string::npos);
  EXPECT_NE(vtu.find("</VTKFile>"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove(path);
  // A folder that cannot be made (a file is in the way; root could make /nonexistent-dir).
  const auto blocker = std::filesystem::temp_directory_path() / "grainwave-cracks-blocker";
  std::ofstream(blocker) << "a file, not a folder";
  EXPECT_THROW(grainwave::dem::write_cracks_vtu(log, (blocker / "cracks.vtu").string()),
               std::runtime_error);
  std::filesystem::remove(blocker);
}

// No crack (a hydrostatic run): a valid VTU with no points, its arrays empty, and the empty
// set's placeholder cell (dem/engine/vtu_writer.hpp) that meshio and ParaView both read.
TEST(LiFjaerCrackLog, EmptyLogWritesAValidEmptyVtu) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "grainwave_test_no_cracks.vtu").string();
  grainwave::dem::write_cracks_vtu(CrackLog{}, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string vtu = text.str();
  EXPECT_NE(vtu.find("NumberOfPoints=\"0\" NumberOfCells=\"1\""), std::string::npos);
  EXPECT_NE(vtu.find("Name=\"types\" format=\"ascii\">\n2\n"), std::string::npos) << vtu;
  EXPECT_NE(vtu.find("Name=\"mode\" format=\"ascii\">\n</DataArray>"), std::string::npos);
  std::filesystem::remove(path);
}

// Eq (9) inside the engine: a bonded pair pulled apart fails in tension once; the engine logs it
// with the pair, the step, the contact point and σ_n = −s_t, and snapshots carry the log.
TEST(LiFjaerCrackLog, EngineLogsTheFailureOfAPulledBond) {
  using namespace grainwave::dem;
  const LiFjaerLaw::Params p;
  Model m;
  m.radius = {kRadius, kRadius};
  m.density = {2650.0, 2650.0};
  m.box.lo = Vec3::Constant(-1.0);
  m.box.hi = Vec3::Constant(1.0);
  m.wall_present.fill(false);
  m.pair_law = LawChoice<LiFjaerLaw>{p};
  m.skin = 0.1 * kRadius;
  std::vector<Vec3> x = {Vec3::Zero(), Vec3(0.0, 0.0, 2.0 * kRadius)};
  Simulation sim(m, x);
  constexpr double kDt = 1e-8;
  sim.controls().fixed_timestep = kDt;
  ASSERT_EQ(sim.bond_touching_pairs(1e-12), 1);
  const Snapshot before = sim.snapshot();
  // Pull j away along z by 1 nm per evaluation until well past failure.
  std::int64_t failed_at = -1;
  for (int s = 1; s <= 2000 && failed_at < 0; ++s) {
    x[1].z() += 1e-9;
    sim.set_position(1, x[1]);
    sim.set_velocity(1, Vec3(0.0, 0.0, 1e-9 / kDt));
    sim.evaluate_forces();
    if (sim.crack_log().size() > 0) failed_at = s;
  }
  ASSERT_GT(failed_at, 0) << "the bond never failed";
  ASSERT_EQ(sim.crack_log().size(), 1u);
  const Crack c = sim.crack_log().cracks()[0];  // a copy: restore() below replaces the log
  EXPECT_EQ(c.mode, BondFailure::tensile);
  EXPECT_EQ(std::min(c.particle_i, c.particle_j), 0u);
  EXPECT_EQ(std::max(c.particle_i, c.particle_j), 1u);
  EXPECT_NEAR(c.normal_stress, -p.s_t, 0.02 * p.s_t);  // within one increment of the threshold
  EXPECT_NEAR(c.position.z(), 0.5 * x[1].z(), 1e-9);   // the middle of the (negative) overlap
  EXPECT_NEAR(std::abs(c.normal.z()), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.radius, kRadius);
  EXPECT_EQ(sim.crack_log().counts().tensile, 1u);
  // More pulling breaks nothing more.
  x[1].z() += 1e-7;
  sim.set_position(1, x[1]);
  sim.evaluate_forces();
  EXPECT_EQ(sim.crack_log().size(), 1u);
  // The log is part of the state: a snapshot keeps it, restoring an earlier one drops it.
  const Snapshot after = sim.snapshot();
  sim.restore(before);
  EXPECT_EQ(sim.crack_log().size(), 0u);
  sim.restore(after);
  ASSERT_EQ(sim.crack_log().size(), 1u);
  EXPECT_EQ(sim.crack_log().cracks()[0].step, c.step);
  EXPECT_EQ(sim.crack_log().counts().tensile, 1u);
}
