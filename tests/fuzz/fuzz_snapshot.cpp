// Fuzz target: an engine state (the payload of a snapshot, re-sealed with a valid checksum, as
// an edited checkpoint would be) restored into a small bonded Li–Fjær model and stepped, and read
// by read_snapshot_spheres — documented errors SnapshotError (restore, read) and
// SimulationFailure (a restored state that cannot be integrated).
#include "dem/engine/simulation.hpp"
#include "lab/genesis.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

namespace gd = grainwave::dem;
namespace lab = grainwave::lab;

// Eight spheres of 0.5 mm on a 2×2×2 grid, just touching, bonded; plates touching them.
gd::Simulation small_model() {
  lab::Specimen s;
  for (int i = 0; i < 8; ++i) {
    s.position.emplace_back(0.5e-3 + 1e-3 * (i & 1), 0.5e-3 + 1e-3 * ((i >> 1) & 1),
                            0.5e-3 + 1e-3 * ((i >> 2) & 1));
    s.radius.push_back(0.5e-3);
  }
  gd::Simulation sim = lab::make_bonded_simulation(
      s, gd::LawChoice<gd::LiFjaerLaw>{}, gd::LawChoice<gd::HertzMindlinLaw>{}, 1e-9, nullptr);
  sim.set_threads(1);
  return sim;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gd::Simulation prototype = small_model();
  const std::vector<unsigned char> payload(data, data + size);
  const gd::Snapshot sealed = gd::seal_snapshot(payload, prototype.model().hash());
  try {
    (void)gd::read_snapshot_spheres(sealed);
  } catch (const gd::SnapshotError&) {
  }
  gd::Simulation sim = prototype;
  try {
    sim.restore(sealed);
  } catch (const gd::SnapshotError&) {
    return 0;
  }
  try {
    sim.run(3);
    (void)sim.state_hash();
    (void)sim.contacts();
  } catch (const gd::SimulationFailure&) {
  }
  return 0;
}
