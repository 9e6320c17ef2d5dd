// Wall and CPU cost of one dynamic probe (P + two S pulses along z, lab/probe.hpp defaults) at
// 4509 elements:
//
//   grainwave-probe-bench [--threads N] [--repeats R] [--stress PA]
//                         [--specimen genesis|stand-in] [--cache FILE] [--build-steps S]
//                         [--settle-quiet-steps N] [--onset-fraction F]
//
// genesis (default): the paper's default specimen (lab::GenesisParams defaults, 4509 elements, the
// specimen of the quick suite), bonded with the Li–Fjær law, Hertz–Mindlin walls, taken along the
// hydrostatic path (1000 MPa/s, α = 0.7, density scaling at 1 µs, as the case runner does) to
// --stress (default 5 MPa); the probe fires at that stage. --cache FILE keeps the loaded state
// (FILE.spheres: the genesis specimen; FILE: a snapshot after the path), so repeated runs skip
// genesis and the path.
// stand-in: the jittered-lattice specimen of tests/lab/test_probe_specimen.hpp (radii 0.4–0.6 mm,
// bonded at zero force, servo-confined for --build-steps steps). It is a poor acoustic medium
// (coordination 3.2, never reaches its servo stress, rattlers keep an RMS speed above the pulse
// amplitude, the arrival never reaches the onset level), kept for comparison with earlier figures.
//
// --settle-quiet-steps and --onset-fraction override those ProbeOptions (for comparisons).
// Prints the specimen, then per repeat the settle and record step counts, every pulse's record,
// onset and whether the silent twin ran, and the wall and process CPU seconds of the probe.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "dem/engine/thread_waiting.hpp"
#include "lab/genesis.hpp"
#include "lab/probe.hpp"
#include "lab/stress_path.hpp"
#include "tests/lab/test_probe_specimen.hpp"

namespace {

namespace dem = grainwave::dem;
namespace lab = grainwave::lab;

double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

void save_spheres(const lab::Specimen& s, const std::filesystem::path& file) {
  std::ofstream out(file);
  out.precision(17);
  out << s.density << ' ' << s.box.lo.transpose() << ' ' << s.box.hi.transpose() << '\n';
  for (std::size_t i = 0; i < s.radius.size(); ++i)
    out << s.position[i].transpose() << ' ' << s.radius[i] << '\n';
}

bool load_spheres(const std::filesystem::path& file, lab::Specimen& s) {
  std::ifstream in(file);
  if (!in) return false;
  in >> s.density >> s.box.lo[0] >> s.box.lo[1] >> s.box.lo[2] >> s.box.hi[0] >> s.box.hi[1] >>
      s.box.hi[2];
  dem::Vec3 x;
  double r;
  while (in >> x[0] >> x[1] >> x[2] >> r) {
    s.position.push_back(x);
    s.radius.push_back(r);
  }
  return !s.radius.empty();
}

dem::Simulation make_bonded(const lab::Specimen& specimen, int threads) {
  double r_min = std::numeric_limits<double>::infinity();
  for (double r : specimen.radius) r_min = std::min(r_min, r);
  int bonds = 0;
  dem::Simulation sim =
      lab::make_bonded_simulation(specimen, dem::LawChoice<dem::LiFjaerLaw>{},
                                  dem::LawChoice<dem::HertzMindlinLaw>{}, 1e-6 * r_min, &bonds);
  sim.set_threads(threads);
  return sim;
}

// The default specimen at `stress` on the hydrostatic path, as a case file with the quick suite's
// specimen, law and numerics would load it.
dem::Simulation genesis_specimen(double stress, int threads, const std::string& cache) {
  lab::Specimen specimen;
  const std::filesystem::path spheres = cache.empty() ? "" : cache + ".spheres";
  if (cache.empty() || !load_spheres(spheres, specimen)) {
    lab::GenesisParams g;
    g.threads = threads;
    specimen = lab::generate_specimen(g);
    if (!cache.empty()) save_spheres(specimen, spheres);
  }
  dem::Simulation sim = make_bonded(specimen, threads);
  if (!cache.empty() && std::filesystem::exists(cache)) {
    sim.load_snapshot(cache);
    return sim;
  }
  sim.controls().local_damping = 0.7;
  sim.controls().track_energy = false;
  sim.controls().density_scaling = true;
  sim.controls().scaled_timestep = 1e-6;
  lab::StressPath path({lab::hydrostatic_segment(stress, 1e9)},
                       {lab::StageRule::Measure::stress, stress});
  path.run(sim);
  if (!cache.empty()) sim.save_snapshot(cache);
  return sim;
}

}  // namespace

GRAINWAVE_BOUNDED_THREAD_SPINNING();

int main(int argc, char** argv) {
  int threads = 2, repeats = 3, build_steps = 3000, settle_quiet_steps = -1;
  double stress = 5e6, onset_fraction = -1.0;
  std::string kind = "genesis", cache;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--threads")
      threads = std::atoi(argv[i + 1]);
    else if (key == "--repeats")
      repeats = std::atoi(argv[i + 1]);
    else if (key == "--stress")
      stress = std::atof(argv[i + 1]);
    else if (key == "--specimen")
      kind = argv[i + 1];
    else if (key == "--cache")
      cache = argv[i + 1];
    else if (key == "--settle-quiet-steps")
      settle_quiet_steps = std::atoi(argv[i + 1]);
    else if (key == "--onset-fraction")
      onset_fraction = std::atof(argv[i + 1]);
    else if (key == "--build-steps")
      build_steps = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr,
                   "unknown option %s (allowed: --threads, --repeats, --stress, --specimen, "
                   "--cache, --build-steps, --settle-quiet-steps, --onset-fraction)\n",
                   argv[i]);
      return 2;
    }
  }
  if (kind != "genesis" && kind != "stand-in") {
    std::fprintf(stderr, "--specimen must be genesis or stand-in, got %s\n", kind.c_str());
    return 2;
  }
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  dem::Simulation sim = kind == "genesis" ? genesis_specimen(stress, threads, cache)
                                          : dem::probe_testing::bonded_specimen(
                                                17, 17, 16, 4509, stress, build_steps);
  sim.set_threads(threads);
  const double build = std::chrono::duration<double>(clock::now() - t0).count();
  std::printf(
      "specimen %s: %zu elements, %d contacts, stress %.3g MPa, force ratio %.2g (build "
      "%.1f s)\n",
      kind.c_str(), sim.size(), sim.contact_count(), sim.wall_stresses().mean() / 1e6,
      sim.unbalanced_force_ratio(), build);
  lab::ProbeOptions options;  // z axis, P 600 kHz + S 400 kHz (both polarizations)
  if (settle_quiet_steps >= 0) options.settle_quiet_steps = settle_quiet_steps;
  if (onset_fraction > 0.0) options.onset_fraction = onset_fraction;
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const auto start = clock::now();
    const double cpu0 = cpu_seconds();
    const lab::ProbeResult result = lab::probe(sim, options);
    seconds.push_back(std::chrono::duration<double>(clock::now() - start).count());
    const double cpu = cpu_seconds() - cpu0;
    std::size_t record_steps = 0;
    const int twin_steps = result.silent_twin_steps;
    for (const auto& tr : result.traces) {
      record_steps += tr.receiver.size();
    }
    std::printf(
        "repeat %d: %.3f s wall, %.3f s CPU, %d threads; settle %d steps (force ratio %.2g), "
        "record %zu steps over %zu pulses + %d silent-twin steps, dt %.3g s (critical %.3g s), "
        "transmitter %zu / receiver %zu elements, distance %.3g mm, residual speed %.3g m/s\n",
        r, seconds.back(), cpu, threads, result.settle_steps, result.settle_force_ratio,
        record_steps, result.traces.size(), twin_steps, result.timestep, result.critical_timestep,
        result.transducers[0].transmitter.size(), result.transducers[0].receiver.size(),
        1e3 * result.transducers[0].distance, result.background_velocity);
    for (const auto& tr : result.traces)
      std::printf("  %s %c%c: %zu samples, onset %.4g us, peak %.3g v0, background %s\n",
                  tr.direction.is_p() ? "P" : "S", "xyz"[tr.direction.axis],
                  "xyz"[tr.direction.polarization], tr.receiver.size(), 1e6 * tr.onset_time,
                  tr.peak_receiver_velocity / tr.amplitude,
                  tr.background_subtracted ? "subtracted" : "no");
  }
  std::sort(seconds.begin(), seconds.end());
  std::printf("one P + two S probes: median %.3f s, min %.3f s (%d repeats, %d threads)\n",
              seconds[seconds.size() / 2], seconds.front(), repeats, threads);
  return 0;
}
