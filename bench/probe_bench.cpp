// Wall cost of one dynamic probe (P + two S pulses along z, dem/probe.hpp defaults) on a bonded
// specimen of 4509 elements: `grainwave-probe-bench [--threads N] [--repeats R] [--stress PA]`.
// The specimen is the jittered-lattice stand-in of tests/dem/test_probe_specimen.hpp (radii
// 0.4–0.6 mm, bonded with the Li–Fjær law at zero force, servo-confined), not the genesis
// specimen. Prints the settle and record step counts and the wall seconds of each repeat.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "dem/probe.hpp"
#include "tests/dem/test_probe_specimen.hpp"

int main(int argc, char** argv) {
#if !defined(GRAINWAVE_WITH_LI_FJAER)
  std::fprintf(stderr, "grainwave-probe-bench needs the Li-Fjaer law (GRAINWAVE_WITH_LI_FJAER)\n");
  return 2;
#else
  int threads = 2, repeats = 3;
  double stress = 5e6;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--threads")
      threads = std::atoi(argv[i + 1]);
    else if (key == "--repeats")
      repeats = std::atoi(argv[i + 1]);
    else if (key == "--stress")
      stress = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s (allowed: --threads, --repeats, --stress)\n",
                   argv[i]);
      return 2;
    }
  }
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  grainwave::dem::Simulation sim =
      grainwave::dem::probe_testing::bonded_specimen(17, 17, 16, 4509, stress, 3000);
  sim.set_threads(threads);
  const double build = std::chrono::duration<double>(clock::now() - t0).count();
  std::printf("specimen: %zu elements, %d contacts, stress %.3g MPa (build %.1f s)\n", sim.size(),
              sim.contact_count(), sim.wall_stresses().mean() / 1e6, build);
  grainwave::dem::ProbeOptions options;  // z axis, P 600 kHz + S 400 kHz (both polarizations)
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const auto start = clock::now();
    const grainwave::dem::ProbeResult result = grainwave::dem::probe(sim, options);
    seconds.push_back(std::chrono::duration<double>(clock::now() - start).count());
    std::size_t record_steps = 0;
    for (const auto& tr : result.traces) record_steps += tr.receiver.size();
    std::printf(
        "repeat %d: %.3f s wall, %d threads; settle %d steps (force ratio %.2g), "
        "record %zu steps over %zu pulses, dt %.3g s (critical %.3g s), "
        "transmitter %zu / receiver %zu elements, distance %.3g mm\n",
        r, seconds.back(), threads, result.settle_steps, result.settle_force_ratio, record_steps,
        result.traces.size(), result.timestep, result.critical_timestep,
        result.transducers[0].transmitter.size(), result.transducers[0].receiver.size(),
        1e3 * result.transducers[0].distance);
  }
  std::sort(seconds.begin(), seconds.end());
  std::printf("one P + two S probes: median %.3f s, min %.3f s (%d repeats, %d threads)\n",
              seconds[seconds.size() / 2], seconds.front(), repeats, threads);
  return 0;
#endif
}
