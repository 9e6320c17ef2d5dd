// Golden tests: small runs of each contact law and of the whole engine, replayed against values
// stored in tests/golden/data/ (tests/golden/README.md: what is stored, the tolerances, how to
// regenerate). Each case runs once per kernel path this host has (the scalar pass always, the
// AVX2 and AVX-512 kits where the CPU has them) and must give
//   - the stored state hash of that path, bit for bit (when the file has one for it), and the
//     scalar path's hash of the same run (every path is the same code: dem/contact/lanes.hpp);
//   - the stored forces, torques, motion, contact forces, histories, wall loads and energies
//     within the case's stated tolerance (a libm's last bits).
// The stored values come from the scalar path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "dem/engine/simulation.hpp"
#include "dem/simd/batch_kernels.hpp"
#include "fmt/core.h"
#include "tests/dem/dem_test_support.hpp"

using namespace grainwave::dem;
namespace gt = grainwave::dem::testing;
using nlohmann::json;

namespace {

// Named channels of one run: each a flat list of doubles (exact integers where they count).
using Channels = std::map<std::string, std::vector<double>>;

void push(std::vector<double>& out, const Vec3& v) {
  out.insert(out.end(), {v.x(), v.y(), v.z()});
}

void add_history(Channels& c, const LinearLaw::History& h) {
  push(c["pair_history.shear_force"], h.shear_force);
}
void add_history(Channels& c, const HertzMindlinLaw::History& h) {
  push(c["pair_history.shear_force"], h.shear_force);
}
void add_history(Channels& c, const LiFjaerLaw::History& h) {
  push(c["pair_history.shear_force"], h.shear_force);
  push(c["pair_history.moment"], h.moment);
  c["pair_history.plastic_overlap"].push_back(h.plastic_overlap);
  c["pair_history.normal_force"].push_back(h.normal_force);
  c["pair_history.state"].push_back(static_cast<double>(h.state));
}

// The active pair slots' histories, in the order of their (id_i, id_j): independent of storage.
void add_pair_histories(Channels& c, const State& st) {
  std::visit(
      [&](const auto& array) {
        std::map<std::pair<int, int>, std::size_t> slots;
        for (std::size_t i = 0; i + 1 < st.pair_start.size(); ++i)
          for (auto k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k) {
            const auto slot = static_cast<std::size_t>(k);
            if (!st.pair_active[slot]) continue;
            const auto j = static_cast<std::size_t>(st.pair_j[slot]);
            slots[{st.id[i], st.id[j]}] = slot;
          }
        for (const auto& [ids, slot] : slots) {
          c["pair_history.ids"].insert(c["pair_history.ids"].end(),
                                       {double(ids.first), double(ids.second)});
          add_history(c, array.history[slot]);
        }
      },
      st.pair_history);
}

Channels record(const Simulation& sim) {
  Channels c;
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    push(c["position"], sim.position(id));
    push(c["velocity"], sim.velocity(id));
    push(c["spin"], sim.spin(id));
    push(c["force"], sim.force(id));
    push(c["torque"], sim.torque(id));
  }
  for (const ContactInfo& k : sim.contacts()) {
    c["contact.ids"].insert(c["contact.ids"].end(), {double(k.id_i), double(k.id_j)});
    c["contact.overlap"].push_back(k.overlap);
    c["contact.normal_force"].push_back(k.normal_force);
    push(c["contact.force_on_j"], k.force_on_j);
    push(c["contact.shear_force"], k.shear_force);
  }
  add_pair_histories(c, sim.state());
  for (int w = 0; w < kWallCount; ++w) {
    c["wall.position"].push_back(sim.wall_position(static_cast<Wall>(w)));
    push(c["wall.force"], sim.state().wall_force[static_cast<std::size_t>(w)]);
  }
  const EnergyBudget& e = sim.energy();
  c["energy"] = {e.kinetic, e.elastic,      e.damping,       e.friction,    e.viscous,
                 e.plastic, e.bond_failure, e.boundary_work, e.mass_scaling};
  const CrackCounts k = sim.crack_log().counts();
  c["cracks"] = {double(k.tensile), double(k.compressive), double(k.shear)};
  c["time"] = {sim.time(), sim.state().dt, double(sim.step_count()), double(sim.state().rebuilds)};
  return c;
}

// Channels compared exactly whatever the path: counts and identities.
bool exact_channel(const std::string& name) {
  return name == "cracks" || name.ends_with(".ids") || name == "pair_history.state";
}

struct GoldenCase {
  std::string name;
  std::string what;
  std::int64_t steps;
  double tolerance;  // relative to each channel's largest magnitude
  std::function<Simulation(KernelIsa kernels)> build;
};

// Random velocities and spins (seeded) so that contacts load, slide and come and go.
void shake(Simulation& sim, unsigned seed, double speed, double spin) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    sim.set_velocity(id, speed * Vec3(g(rng), g(rng), g(rng)));
    sim.set_spin(id, spin * Vec3(g(rng), g(rng), g(rng)));
  }
}

const HertzMindlinLaw::Params kWallHertz{10e9, 0.2, 0.3, 0.5};

// The pack's simulation with these laws, a 0.02 mm skin and the chosen pair-kernel path.
Simulation pack_simulation(gt::Pack p, const PairLaw& pair, const WallLaw& wall,
                           KernelIsa kernels) {
  p.model.pair_law = pair;
  p.model.wall_law = wall;
  p.model.skin = 0.02e-3;
  Simulation sim(p.model, p.positions);
  sim.set_kernel_isa(kernels);
  return sim;
}

Simulation linear_pack(KernelIsa kernels) {
  Simulation sim =
      pack_simulation(gt::jittered_lattice(4, 1.95e-3, 0.95e-3, 1.0e-3, 0.05e-3, 5, 0.0),
                      LawChoice<LinearLaw>{{2e6, 1e6, 0.4, 0.6}},
                      LawChoice<LinearLaw>{{4e6, 2e6, 0.3, 0.6}}, kernels);
  shake(sim, 3, 0.3, 200.0);
  sim.controls().local_damping = 0.1;
  sim.set_wall_servo(Wall::x_max, 1e5, 0.5, 0.5);
  return sim;
}

Simulation hertz_mindlin_pack(KernelIsa kernels) {
  Simulation sim =
      pack_simulation(gt::jittered_lattice(5, 1.95e-3, 0.9e-3, 1.0e-3, 0.05e-3, 23, 0.0),
                      LawChoice<HertzMindlinLaw>{{10e9, 0.2, 0.3, 0.5}},
                      LawChoice<HertzMindlinLaw>{kWallHertz}, kernels);
  shake(sim, 9, 0.5, 200.0);
  sim.controls().local_damping = 0.1;
  sim.set_wall_servo(Wall::z_max, 2e5, 0.5, 0.5);
  sim.prescribe_velocity(sim.define_group({3, 40, 41, 42}), Vec3(0.02, -0.01, 0.03));
  return sim;
}

Simulation li_fjaer_pack(KernelIsa kernels, const LiFjaerLaw::Params& law, unsigned seed) {
  Simulation sim =
      pack_simulation(gt::jittered_lattice(5, 1.95e-3, 0.95e-3, 1.0e-3, 0.05e-3, 31, 0.0),
                      LawChoice<LiFjaerLaw>{law}, LawChoice<HertzMindlinLaw>{kWallHertz}, kernels);
  sim.bond_touching_pairs(0.01e-3);
  shake(sim, seed, 0.6, 600.0);
  sim.controls().local_damping = 0.05;
  sim.set_wall_servo(Wall::z_max, 5e5, 0.5, 0.5);
  return sim;
}

LiFjaerLaw::Params literal_readings() {
  LiFjaerLaw::Params law;
  law.plastic_fraction_reading = PlasticFractionReading::product;
  law.gap_plasticity = GapPlasticity::literal;
  law.bonded_plasticity_condition = BondedPlasticityCondition::literal;
  law.bending_law = BendingLaw::literal;
  return law;
}

// The whole engine quasi-statically: six servo plates squeeze a bonded pack under density
// scaling and local damping (automatic Δt, mass scaling, neighbour rebuilds, crack log).
Simulation servo_compaction(KernelIsa kernels) {
  Simulation sim = pack_simulation(
      gt::jittered_lattice(6, 1.95e-3, 0.95e-3, 1.0e-3, 0.05e-3, 41, 0.01e-3),
      LawChoice<LiFjaerLaw>{LiFjaerLaw::Params{}}, LawChoice<HertzMindlinLaw>{kWallHertz}, kernels);
  sim.bond_touching_pairs(0.01e-3);
  sim.controls().local_damping = 0.7;
  sim.controls().density_scaling = true;
  sim.controls().scaled_timestep = 2e-8;
  for (int w = 0; w < kWallCount; ++w)
    sim.set_wall_servo(static_cast<Wall>(w), w >= 4 ? 8e6 : 3e6, 0.5, 0.5);
  return sim;
}

// Tolerances decided before the values were stored: the same code on the same arithmetic
// reproduces bitwise, and every path is the same code (the lane passes, dem/contact/lanes.hpp);
// 1e-12 allows only a libm's last-bit differences on another machine.
std::vector<GoldenCase> golden_cases() {
  return {
      {"linear-pack", "64 spheres, linear law for pairs and plates, shaken, one servo plate", 150,
       1e-12, linear_pack},
      {"hertz-mindlin-pack", "125 spheres, Hertz-Mindlin, shaken, servo plate, prescribed group",
       150, 1e-12, hertz_mindlin_pack},
      {"li-fjaer-bonded-pack",
       "125 bonded spheres, Li-Fjaer recommended readings, shaken until bonds fail", 200, 1e-12,
       [](KernelIsa k) { return li_fjaer_pack(k, LiFjaerLaw::Params{}, 13); }},
      {"li-fjaer-literal-readings",
       "125 bonded spheres, Li-Fjaer with every [I] switch on its literal reading, shaken", 200,
       1e-12, [](KernelIsa k) { return li_fjaer_pack(k, literal_readings(), 17); }},
      {"engine-servo-compaction",
       "216 bonded spheres squeezed by six servo plates (3/3/8 MPa), density scaling, damping",
       1500, 1e-12, servo_compaction},
  };
}

std::filesystem::path golden_file(const std::string& name) {
  return std::filesystem::path(GRAINWAVE_GOLDEN_DIR) / (name + ".json");
}

bool regenerating() {
  const char* v = std::getenv("GRAINWAVE_REGENERATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

struct PathRun {
  std::string path;  // "scalar" or the kernels' name
  Channels channels;
  std::uint64_t hash;
};

std::vector<PathRun> run_every_path(const GoldenCase& gc) {
  std::vector<PathRun> runs;
  for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::avx2, KernelIsa::avx512}) {
    if (!kernel_isa_supported(isa)) continue;
    Simulation sim = gc.build(isa);
    sim.set_threads(2);
    sim.run(gc.steps);
    runs.push_back({kernel_isa_name(isa), record(sim), sim.state_hash()});
  }
  return runs;
}

void write_golden(const GoldenCase& gc, const std::vector<PathRun>& runs) {
  json old;
  if (std::ifstream in(golden_file(gc.name)); in) old = json::parse(in, nullptr, false);
  json j;
  j["case"] = gc.name;
  j["what"] = gc.what;
  j["steps"] = gc.steps;
  j["tolerance"] = gc.tolerance;
  j["state_hash"] =
      old.is_object() && old.contains("state_hash") ? old["state_hash"] : json::object();
  for (const PathRun& r : runs) j["state_hash"][r.path] = fmt::format("{:016x}", r.hash);
  j["channels"] = runs.front().channels;  // the scalar path's
  std::filesystem::create_directories(golden_file(gc.name).parent_path());
  // One line per channel: readable diffs, a quarter of the size of one number per line.
  std::ofstream out(golden_file(gc.name));
  out << "{\n";
  for (const auto& [key, value] : j.items())
    if (key != "channels") out << " " << json(key).dump() << ": " << value.dump() << ",\n";
  out << " \"channels\": {\n";
  for (auto it = j["channels"].begin(); it != j["channels"].end(); ++it)
    out << "  " << json(it.key()).dump() << ": " << it.value().dump()
        << (std::next(it) == j["channels"].end() ? "\n" : ",\n");
  out << " }\n}\n";
}

double largest_magnitude(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

void expect_channels(const Channels& stored, const Channels& got, double tolerance,
                     const std::string& path) {
  for (const auto& [name, want] : stored) {
    SCOPED_TRACE(path + " path, channel " + name);
    ASSERT_TRUE(got.contains(name));
    const std::vector<double>& have = got.at(name);
    ASSERT_EQ(have.size(), want.size());
    const double bound = exact_channel(name) ? 0.0 : tolerance * largest_magnitude(want);
    std::size_t worst = 0;
    double worst_diff = 0.0;
    for (std::size_t k = 0; k < want.size(); ++k)
      if (std::abs(have[k] - want[k]) > worst_diff)
        worst_diff = std::abs(have[k] - want[k]), worst = k;
    EXPECT_LE(worst_diff, bound) << "largest difference at element " << worst << ": stored "
                                 << want[worst] << ", now " << have[worst];
  }
  EXPECT_EQ(got.size(), stored.size()) << "the run records channels the file does not have";
}

// gtest prints a parameter by its bytes unless told otherwise.
void PrintTo(const GoldenCase& gc, std::ostream* os) {
  *os << gc.name;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, EveryPathReplaysTheStoredRun) {
  const GoldenCase& gc = GetParam();
  const std::vector<PathRun> runs = run_every_path(gc);
  if (regenerating()) {
    write_golden(gc, runs);
    GTEST_SKIP() << "regenerated " << golden_file(gc.name);
  }
  std::ifstream in(golden_file(gc.name));
  ASSERT_TRUE(in) << golden_file(gc.name) << " is missing: regenerate (tests/golden/README.md)";
  const json stored = json::parse(in);
  ASSERT_EQ(stored.at("steps").get<std::int64_t>(), gc.steps);
  const Channels want = stored.at("channels").get<Channels>();
  for (const PathRun& r : runs) {
    // Every kit runs the same lane code (dem/contact/lanes.hpp) and the scalar step's
    // operations: the scalar path's run to the bit, whatever the laws.
    EXPECT_EQ(r.hash, runs.front().hash) << "the " << r.path << " path left the scalar path's run";
    if (stored.at("state_hash").contains(r.path)) {
      EXPECT_EQ(fmt::format("{:016x}", r.hash), stored["state_hash"][r.path].get<std::string>())
          << r.path << " path: the state hash moved";
    }
    expect_channels(want, r.channels, gc.tolerance, r.path);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::ValuesIn(golden_cases()), [](const auto& info) {
  std::string n = info.param.name;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
});

// The cases must exercise what they say: a check that cannot fail is no check.
TEST(GoldenCoverage, TheCasesExerciseSlidingFailuresAndTheServo) {
  const std::vector<GoldenCase> cases = golden_cases();
  for (const GoldenCase& gc : cases) {
    SCOPED_TRACE(gc.name);
    Simulation sim = gc.build(KernelIsa::scalar);
    sim.run(gc.steps);
    EXPECT_GT(sim.contact_count(), 20);
    EXPECT_GT(sim.energy().friction + sim.energy().plastic, 0.0) << "no contact slid or yielded";
    if (gc.name.starts_with("li-fjaer")) {
      EXPECT_GT(sim.crack_log().size(), 0u) << "no bond failed";
    }
    if (gc.name.starts_with("engine")) {
      EXPECT_TRUE(sim.state().masses_scaled);
      for (int w = 0; w < kWallCount; ++w)
        EXPECT_GT(sim.wall_stress(static_cast<Wall>(w)), 0.3e6) << "plate " << w << " unloaded";
    }
  }
}

}  // namespace
