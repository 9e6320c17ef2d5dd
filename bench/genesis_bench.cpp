// Cost of specimen genesis (lab/genesis.hpp) phase by phase:
//   grainwave-genesis-bench [--threads T] [--KEY VALUE ...]
// KEY is a GenesisParams field (count, porosity, seed, unbalanced_force_ratio, local_damping,
// initial_radius_factor, expansion_stages, floater_iterations, ...; --help lists them). Defaults:
// GenesisParams' (the paper's specimen: 4509 elements, radii 0.40-0.60 mm, porosity 0.39). Prints
// every progress line of genesis with the wall and CPU seconds since the start (CPU of the whole
// process: all threads), then one JSON
// line with the statistics, the steps (total and by phase: expansion, compaction, isotropic stress,
// friction tuning, floater reduction) and the totals.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>

#include "dem/engine/thread_waiting.hpp"
#include "lab/genesis.hpp"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

GRAINWAVE_BOUNDED_THREAD_SPINNING();

int main(int argc, char** argv) {
  grainwave::lab::GenesisParams p;
  auto real = [](double& field) { return [&field](const char* v) { field = std::atof(v); }; };
  auto integer = [](int& field) { return [&field](const char* v) { field = std::atoi(v); }; };
  std::map<std::string, std::function<void(const char*)>> options = {
      {"count", integer(p.count)},
      {"radius_min", real(p.radius_min)},
      {"radius_max", real(p.radius_max)},
      {"porosity", real(p.porosity)},
      {"aspect", real(p.aspect)},
      {"density", real(p.density)},
      {"seed", [&](const char* v) { p.seed = std::strtoull(v, nullptr, 10); }},
      {"stress", real(p.stress)},
      {"compaction_stress", real(p.compaction_stress)},
      {"normal_stiffness", real(p.normal_stiffness)},
      {"friction", real(p.friction)},
      {"initial_radius_factor", real(p.initial_radius_factor)},
      {"expansion_stages", integer(p.expansion_stages)},
      {"expansion_solid_fraction", real(p.expansion_solid_fraction)},
      {"local_damping", real(p.local_damping)},
      {"timestep_scale", real(p.timestep_scale)},
      {"unbalanced_force_ratio", real(p.unbalanced_force_ratio)},
      {"wall_step_fraction", real(p.wall_step_fraction)},
      {"floater_iterations", integer(p.floater_iterations)},
      {"floater_growth", real(p.floater_growth)},
      {"threads", integer(p.threads)},
  };
  for (int i = 1; i < argc; i += 2) {
    std::string key = argv[i];
    if (key.rfind("--", 0) == 0) key = key.substr(2);
    const auto it = options.find(key);
    if (it == options.end() || i + 1 >= argc) {
      std::fprintf(stderr, "usage: %s [--KEY VALUE ...]; KEY one of:", argv[0]);
      for (const auto& [name, set] : options) std::fprintf(stderr, " %s", name.c_str());
      std::fprintf(stderr, "\n");
      return key == "help" ? 0 : 2;
    }
    it->second(argv[i + 1]);
  }
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  p.progress = [&](const std::string& line) {
    std::printf("[%8.1f s wall %8.1f s cpu] %s\n", wall(), cpu_seconds() - cpu_start, line.c_str());
    std::fflush(stdout);
  };
  try {
    const grainwave::lab::Specimen s = grainwave::lab::generate_specimen(p);
    const grainwave::lab::GenesisStats& st = s.stats;
    std::printf(
        "{\"count\": %d, \"threads\": %d, \"steps\": %lld, \"wall_seconds\": %.1f, "
        "\"cpu_seconds\": %.1f, \"phase_steps\": [%lld, %lld, %lld, %lld, %lld], \"porosity\": "
        "%.5f, \"floaters_before_reduction\": %d, "
        "\"floaters\": %d, \"coordination\": %.4f, \"mechanical_coordination\": %.4f, "
        "\"unbalanced_force_ratio\": %.5f, \"locked_in_stress_Pa\": %.1f, "
        "\"wall_stress_Pa\": [%.1f, %.1f, %.1f]}\n",
        p.count, p.threads, static_cast<long long>(st.steps), wall(), cpu_seconds() - cpu_start,
        static_cast<long long>(st.expansion_steps), static_cast<long long>(st.compaction_steps),
        static_cast<long long>(st.isotropic_stress_steps),
        static_cast<long long>(st.friction_tuning_steps), static_cast<long long>(st.floater_steps),
        st.porosity, st.floaters_before_reduction, st.floaters, st.coordination,
        st.mechanical_coordination, st.unbalanced_force_ratio, st.locked_in_stress,
        st.wall_stress[0], st.wall_stress[1], st.wall_stress[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "genesis failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
