// Case kind `determinism` (cross-check 10, numerics): the engine's reproducibility promises
// (dem/engine/simulation.hpp) checked on a small specimen of a case file under a load that breaks
// bonds — lateral walls servo-held at `stress`, the axial walls closing at `strain_rate`:
//
//   thread_hash_mismatch         the full State hash after `steps` steps on 1 thread and on
//                                `threads` threads differ (1) or not (0): results are bitwise
//                                identical for any thread count
//   snapshot_hash_mismatch       a run snapshotted in memory half-way and restored into a fresh
//                                simulation ends on another hash than the uninterrupted run
//   snapshot_file_hash_mismatch  the same through a snapshot file (save_snapshot/load_snapshot)
//   cracks                       bond failures during the run (the check covers the crack log
//                                only if there are some)
//   steps
//
//   kind: determinism
//   case: {...a case file: specimen, law, wall_law, numerics; its path is not used...}
//   stress: 5 MPa
//   strain_rate: 2                # 1/s, compression
//   steps: 6000
//   threads: 2
#include <fmt/core.h>

#include <filesystem>
#include <limits>

#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

struct DeterminismSpec {
  CaseSpec spec;
  double stress = 5e6;
  double strain_rate = 2.0;
  int steps = 6000;
  int threads = 2;
};

// A fresh simulation of the specimen under the load of the check.
dem::Simulation loaded_simulation(const DeterminismSpec& d, const lab::Specimen& specimen,
                                  int threads) {
  double r_min = std::numeric_limits<double>::infinity();
  for (double r : specimen.radius) r_min = std::min(r_min, r);
  dem::Simulation sim = lab::make_bonded_simulation(specimen, d.spec.pair_law, d.spec.wall_law,
                                                    d.spec.bond_gap_tolerance * r_min, nullptr);
  sim.set_threads(threads);
  sim.controls().local_damping = d.spec.local_damping;
  sim.controls().density_scaling = d.spec.density_scaling;
  sim.controls().scaled_timestep = d.spec.density_scaling ? d.spec.scaled_timestep : 0.0;
  sim.controls().track_energy = true;  // the energy accumulators are part of the hash
  for (dem::Wall w : {dem::Wall::x_min, dem::Wall::x_max, dem::Wall::y_min, dem::Wall::y_max})
    sim.set_wall_servo(w, d.stress, d.spec.path_controls.servo_relaxation,
                       d.spec.path_controls.servo_max_velocity);
  const dem::Box box = sim.wall_box();
  const double v = 0.5 * d.strain_rate * (box.hi[2] - box.lo[2]);
  sim.set_wall_velocity(dem::Wall::z_min, v);
  sim.set_wall_velocity(dem::Wall::z_max, -v);
  return sim;
}

}  // namespace

CaseKind determinism_case_kind() {
  CaseKind kind;
  kind.name = "determinism";
  kind.summary =
      "bitwise reproducibility: 1 vs n threads, in-memory and file snapshot round trips, under a "
      "load that breaks bonds";
  kind.quantities = {"thread_hash_mismatch", "snapshot_hash_mismatch",
                     "snapshot_file_hash_mismatch", "cracks", "steps"};
  kind.expected_seconds = 20.0;
  kind.warms_up = true;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    DeterminismSpec d;
    d.spec = read_case(c.section("case"), CaseUse::suite);
    if (d.spec.source != CaseSpec::Source::generate)
      c.fail("case", "determinism needs a generated specimen");
    d.stress = c.quantity("stress", Dimension::pressure, d.stress, Bounds::positive());
    if (c.has("strain_rate"))
      d.strain_rate = read_strain_rate(c, "strain_rate", Bounds::positive());
    d.steps = static_cast<int>(c.integer("steps", d.steps, 2, 10'000'000));
    d.threads = static_cast<int>(c.integer("threads", d.threads, 2, 256));
    return [d](const CaseContext& ctx) -> Measurements {
      const lab::Specimen specimen = suite_specimen(d.spec, ctx);
      if (ctx.warm_up) return {};
      const int half = d.steps / 2;

      ctx.report("1 thread");
      dem::Simulation serial = loaded_simulation(d, specimen, 1);
      serial.run(d.steps);
      const std::uint64_t serial_hash = serial.state_hash();

      ctx.report(fmt::format("{} threads, snapshot at step {}", d.threads, half));
      dem::Simulation parallel = loaded_simulation(d, specimen, d.threads);
      parallel.run(half);
      const dem::Snapshot snapshot = parallel.snapshot();
      const std::filesystem::path file = ctx.out_dir / "determinism.snapshot";
      parallel.save_snapshot(file);
      parallel.run(d.steps - half);
      const std::uint64_t parallel_hash = parallel.state_hash();

      ctx.report("restored from memory");
      dem::Simulation restored = loaded_simulation(d, specimen, d.threads);
      restored.restore(snapshot);
      restored.run(d.steps - half);

      ctx.report("restored from the file");
      dem::Simulation from_file = loaded_simulation(d, specimen, d.threads);
      from_file.load_snapshot(file);
      from_file.run(d.steps - half);
      std::filesystem::remove(file);

      return Measurements{
          {"thread_hash_mismatch", serial_hash == parallel_hash ? 0.0 : 1.0},
          {"snapshot_hash_mismatch", restored.state_hash() == parallel_hash ? 0.0 : 1.0},
          {"snapshot_file_hash_mismatch", from_file.state_hash() == parallel_hash ? 0.0 : 1.0},
          {"cracks", double(parallel.crack_log().size())},
          {"steps", double(parallel.step_count())}};
    };
  };
  return kind;
}

}  // namespace grainwave::verification
