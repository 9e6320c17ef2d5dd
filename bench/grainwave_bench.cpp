// grainwave-bench: whole-run engine timings on the standard case (bench/README.md).
//
//   grainwave-bench engine --law hertz-mindlin --packing FILE --steps 2000 --threads T [--json]
//                          [--warmup 300] [--bonded] [--kernels vector|scalar|avx2|avx512]
//
// Reads a packing (`# L <edge> N <count> ...` then `x y z r` per line), builds six fixed walls on
// the box faces, density 2650 kg/m³, Hertz–Mindlin E = 10 GPa, ν = 0.2, μ = 0.3, e = 0.5 for
// particles and walls, dt = 2e-7 s, skin 0.1 mm, no damping, no gravity. Warm-up steps are
// untimed; the figure is N × steps / seconds of the timed steps only. `--kernels` picks the passes
// (Simulation::set_kernel_isa; vector: the widest kit the CPU runs, the default); the JSON's
// `kernels` says which pass ran the pairs.
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/hash.hpp"
#include "dem/engine/simulation.hpp"
#include "dem/engine/thread_waiting.hpp"

namespace {

using grainwave::dem::Vec3;

struct Packing {
  double edge = 0.0;
  std::vector<Vec3> centre;
  std::vector<double> radius;
};

Packing read_packing(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open packing " + file);
  Packing p;
  std::string line;
  long count = -1;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::istringstream is(line);
    if (line[0] == '#') {
      std::string key;
      is.ignore(1);
      while (is >> key) {
        if (key == "L")
          is >> p.edge;
        else if (key == "N")
          is >> count;
        else {
          std::string value;
          is >> value;
        }
      }
      continue;
    }
    double x, y, z, r;
    if (!(is >> x >> y >> z >> r))
      throw std::runtime_error(file + ":" + std::to_string(line_no) + ": expected 'x y z r'");
    p.centre.emplace_back(x, y, z);
    p.radius.push_back(r);
  }
  if (!(p.edge > 0.0)) throw std::runtime_error(file + ": header has no box edge 'L'");
  if (count >= 0 && count != static_cast<long>(p.radius.size()))
    throw std::runtime_error(file + ": header says N " + std::to_string(count) + ", file has " +
                             std::to_string(p.radius.size()) + " spheres");
  return p;
}

long peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss * 1024L;
}

// CPU time of the whole process (all threads): on a shared machine the wall-clock figure also
// measures the neighbours; N × steps / cpu_seconds × threads shows what the code itself does.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// FNV-1a over the bytes of every particle's position, velocity and spin, by id: equal for two
// builds whose runs are bitwise identical in the motion, even if the contact storage changed
// (state_hash covers the whole State, contact histories included).
unsigned long long motion_hash(const grainwave::dem::Simulation& sim) {
  std::uint64_t h = grainwave::common::kFnv1aBasis;
  auto add = [&](const Vec3& v) { h = grainwave::common::fnv1a(h, v.data(), 3 * sizeof(double)); };
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    add(sim.position(id));
    add(sim.velocity(id));
    add(sim.spin(id));
  }
  return h;
}

int usage(const char* msg) {
  std::cerr << "grainwave-bench: " << msg << "\n"
            << "usage: grainwave-bench engine --law NAME --packing FILE [--steps 2000] "
               "[--threads 1] [--warmup 300] [--bonded] [--kernels vector|scalar|avx2|avx512] "
               "[--team adaptive|fixed] [--json]\n";
  return 2;
}

}  // namespace

GRAINWAVE_BOUNDED_THREAD_SPINNING();

int main(int argc, char** argv) {
  using namespace grainwave::dem;
  if (argc < 2 || std::string(argv[1]) != "engine") return usage("the only benchmark is 'engine'");
  std::string law = "hertz-mindlin", packing_file;
  long steps = 2000, warmup = 300;
  int threads = 1;
  bool json = false, bonded = false, adaptive_team = true;
  KernelIsa kernels = best_kernel_isa();
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++a];
    };
    try {
      if (arg == "--law")
        law = value();
      else if (arg == "--packing")
        packing_file = value();
      else if (arg == "--steps")
        steps = std::stol(value());
      else if (arg == "--warmup")
        warmup = std::stol(value());
      else if (arg == "--threads")
        threads = std::stoi(value());
      else if (arg == "--json")
        json = true;
      else if (arg == "--bonded")
        bonded = true;
      else if (arg == "--kernels") {
        const std::string k = value();
        bool known = k == "vector";
        for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::avx2, KernelIsa::avx512})
          if (k == kernel_isa_name(isa)) kernels = isa, known = true;
        if (!known)
          return usage(
              ("--kernels " + k + ": allowed values are vector, scalar, avx2, avx512").c_str());
      } else if (arg == "--team") {
        const std::string t = value();
        if (t != "adaptive" && t != "fixed")
          return usage(("--team " + t + ": allowed values are adaptive, fixed").c_str());
        adaptive_team = t == "adaptive";
      } else
        return usage(("unknown option " + arg).c_str());
    } catch (const std::exception& e) {
      return usage(e.what());
    }
  }
  if (packing_file.empty()) return usage("--packing FILE is required");
  if (steps <= 0 || warmup < 0 || threads <= 0) return usage("steps, threads must be > 0");
  try {
    const long rss_before = peak_rss_bytes();
    Packing p = read_packing(packing_file);
    Model model;
    model.radius = p.radius;
    model.density.assign(p.radius.size(), 2650.0);
    model.box.lo = Vec3::Zero();
    model.box.hi = Vec3::Constant(p.edge);
    model.skin = 1e-4;
    model.pair_law = law_by_name<PairLaw>(law);
    HertzMindlinLaw::Params hm{10e9, 0.2, 0.3, 0.5};
    if (auto* c = std::get_if<LawChoice<HertzMindlinLaw>>(&model.pair_law)) c->params = hm;
    model.wall_law = LawChoice<HertzMindlinLaw>{hm};
    Simulation sim(std::move(model), p.centre);
    p = Packing{};  // the file's copy is not engine memory: keep it out of peak_rss_bytes
    sim.set_threads(threads);
    sim.set_kernel_isa(kernels);
    sim.set_adaptive_team(adaptive_team);
    sim.controls().fixed_timestep = 2e-7;
    sim.controls().track_energy = false;
    if (bonded) {
      try {
        sim.bond_touching_pairs(0.0);
      } catch (const std::logic_error& e) {
        return usage(e.what());
      }
    }
    sim.run(warmup);
    const auto rebuilds_before = sim.state().rebuilds;
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(steps);
    const auto t1 = std::chrono::steady_clock::now();
    const double cpu = cpu_seconds() - c0;
    const double seconds = std::chrono::duration<double>(t1 - t0).count();
    const double n = static_cast<double>(sim.size());
    const double rate = n * steps / seconds;
    const long rss = peak_rss_bytes();
    const double cpp = sim.contacts_per_particle();
    const long rebuilds = static_cast<long>(sim.state().rebuilds - rebuilds_before);
    // Which pass computed the pair contacts.
    const char* pair_kernels =
        sim.pair_kernel_vectorized() ? kernel_isa_name(sim.kernel_isa()) : "scalar";
    // The team the governor ended on, and its trials over warm-up and timed steps.
    const TeamGovernor& team = sim.team_governor();
    if (json) {
      std::printf(
          "{\"benchmark\": \"engine\", \"law\": \"%s\", \"bonded\": %s, \"particles\": %ld, "
          "\"steps\": %ld, \"threads\": %d, \"seconds\": %.6f, \"particle_steps_per_s\": %.6e, "
          "\"contacts_per_particle\": %.4f, \"peak_rss_bytes\": %ld, "
          "\"state_bytes_per_particle\": %.1f, \"rss_growth_bytes_per_particle\": %.1f, "
          "\"rebuilds_timed\": %ld, \"cpu_seconds\": %.6f, \"state_hash\": \"%016llx\", "
          "\"motion_hash\": \"%016llx\", \"kernels\": \"%s\", \"team\": \"%s\", "
          "\"team_at_end\": %d, \"team_trials\": %ld, \"team_moves\": %ld}\n",
          law.c_str(), bonded ? "true" : "false", static_cast<long>(n), steps, threads, seconds,
          rate, cpp, rss, double(sim.state_bytes()) / n, double(rss - rss_before) / n, rebuilds,
          cpu, static_cast<unsigned long long>(sim.state_hash()), motion_hash(sim), pair_kernels,
          adaptive_team ? "adaptive" : "fixed", team.current(), team.trials(), team.moves());
    } else {
      std::printf(
          "engine %s%s: %ld particles, %ld steps, %d thread(s): %.3f s, %.3e particle-steps/s, "
          "%.3f contacts/particle, peak RSS %.1f MB (%.0f B/particle state), %ld rebuild(s), "
          "%.3f s CPU, state hash %016llx, motion hash %016llx, %s pair kernel, %s team (%d at "
          "the end, %ld trials, %ld moves)\n",
          law.c_str(), bonded ? " (bonded)" : "", static_cast<long>(n), steps, threads, seconds,
          rate, cpp, rss / 1e6, double(sim.state_bytes()) / n, rebuilds, cpu,
          static_cast<unsigned long long>(sim.state_hash()), motion_hash(sim), pair_kernels,
          adaptive_team ? "adaptive" : "fixed", team.current(), team.trials(), team.moves());
    }
  } catch (const std::exception& e) {
    std::cerr << "grainwave-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
