// Case kind `peer-comparison`: grainwave against LAMMPS or LIGGGHTS (verification/peer_codes.hpp)
// from the same start state, with the same constants and plate motion:
//
//   1. the case's generated specimen (unbonded, Hertz–Mindlin grains and plates) is taken by
//      grainwave along the case's own path and held until quiet: the start state,
//      exported with its plate box (all codes start there, at rest, their plates on the box);
//   2. each code moves the plates at constant speed: `uniaxial-strain` (z plates in at
//      `strain_rate`, lateral plates still) or `isotropic` (all six in at it), `until_strain`,
//      true masses, no local damping, a fixed Δt (`timestep`), the laws' dashpots;
//   3. plate stresses at `samples` moments; coordination and stored normal (Hertz) energy of the
//      end positions, evaluated for both codes by the same function here.
//
// Measurements: stress_difference_axial / _lateral (largest |σ_peer/σ_grainwave − 1| over the
// samples), coordination_difference, elastic_energy_difference (|peer/grainwave − 1| at the end),
// and the values behind them. DIR/curves.csv: strain and both codes' plate stresses.
//
//   kind: peer-comparison
//   peer: lammps                 # lammps | liggghts
//   case: {specimen: {...generated, bonds: false}, law: {name: hertz-mindlin, ...},
//          wall_law: {name: hertz-mindlin, ...},
//          path: {type: hydrostatic, stress: 0.8 MPa, stress_rate: 200 MPa/s}}  # to the start
//   path: uniaxial-strain        # uniaxial-strain | isotropic
//   strain_rate: 2 /s
//   until_strain: 0.003
//   timestep: 0.1 us
//   samples: 30
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "common/atomic_file.hpp"
#include "lab/strain_field.hpp"
#include "verification/case_file.hpp"
#include "verification/case_kinds.hpp"
#include "verification/case_runner.hpp"
#include "verification/peer_codes.hpp"
#include "verification/stress_path_case.hpp"

namespace grainwave::verification {

namespace {

struct PeerCase {
  CaseSpec spec;
  Peer peer = Peer::lammps;
  double strain_rate = 2.0, until_strain = 3e-3, timestep = 1e-7;
  bool isotropic = false;
  int samples = 30;
};

const dem::HertzMindlinLaw::Params& hm(const auto& law) {
  return std::get<dem::LawChoice<dem::HertzMindlinLaw>>(law).params;
}

// Step 1: the specimen along the case's path and settled, as an exported specimen.
ExportedSpecimen start_state(const PeerCase& c, const lab::Specimen& specimen, int threads) {
  dem::Simulation sim = case_simulation(specimen, c.spec, threads, nullptr);
  lab::Segment settle;
  settle.name = "settle";
  settle.axes = {lab::AxisProgram::hold(), lab::AxisProgram::hold(), lab::AxisProgram::hold()};
  settle.quiet_force_ratio = 1e-4;
  settle.max_steps = 2'000'000;
  std::vector<lab::Segment> segments = c.spec.segments;
  segments.push_back(settle);
  lab::StressPath path(segments, c.spec.stages, c.spec.path_controls);
  path.run(sim);
  lab::Specimen settled = specimen;
  settled.position = lab::positions_by_id(sim);
  settled.box = sim.wall_box();
  ExportedSpecimen e;
  e.spheres = spheres_of(settled);
  e.density = specimen.density;
  e.provenance = "grainwave peer-comparison start state";
  return e;
}

PeerSetup peer_setup(const PeerCase& c, const ExportedSpecimen& start) {
  PeerSetup s;
  s.start = start;
  const auto& grain = hm(c.spec.pair_law);
  s.youngs_modulus = grain.youngs_modulus;
  s.poisson_ratio = grain.poisson_ratio;
  s.restitution = grain.restitution;
  s.grain_friction = grain.friction_coefficient;
  s.platen_friction = hm(c.spec.wall_law).friction_coefficient;
  s.timestep = c.timestep;
  for (int a = 0; a < 3; ++a) {
    const double length = start.spheres.box.hi[a] - start.spheres.box.lo[a];
    s.plate_speed[a] = (c.isotropic || a == 2) ? 0.5 * c.strain_rate * length : 0.0;
  }
  const auto total =
      static_cast<std::int64_t>(std::ceil(c.until_strain / c.strain_rate / c.timestep));
  s.every = static_cast<int>(std::max<std::int64_t>(1, total / c.samples));
  s.steps = static_cast<std::int64_t>(s.every) * c.samples;
  return s;
}

// Step 2 in grainwave: the same plate motion, forces sampled as the peers sample theirs.
PeerRun grainwave_run(const PeerCase& c, const PeerSetup& s, int threads) {
  lab::Specimen start = specimen_of(s.start.spheres, s.start.density);
  start.platens = lab::PlatenPlacement::box;
  dem::Simulation sim =
      lab::make_bonded_simulation(start, c.spec.pair_law, c.spec.wall_law, -1.0, nullptr, s.skin);
  sim.set_threads(threads);
  sim.controls().local_damping = 0.0;
  sim.controls().density_scaling = false;
  sim.controls().fixed_timestep = s.timestep;
  sim.controls().track_energy = false;
  for (int a = 0; a < 3; ++a) {
    sim.set_wall_velocity(static_cast<dem::Wall>(2 * a), s.plate_speed[a]);
    sim.set_wall_velocity(static_cast<dem::Wall>(2 * a + 1), -s.plate_speed[a]);
  }
  PeerRun run;
  const auto started = std::chrono::steady_clock::now();
  for (std::int64_t step = s.every; step <= s.steps; step += s.every) {
    sim.run(s.every);
    run.step.push_back(step);
    // The normal force of the particles on each plate (compression > 0), as the peers report.
    std::array<double, 6> f{};
    for (int w = 0; w < 6; ++w) {
      const double along = sim.state().wall_force[w][w / 2];
      f[w] = w % 2 == 1 ? along : -along;
    }
    run.wall_force.push_back(f);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  for (const dem::Vec3& x : lab::positions_by_id(sim)) run.position.push_back({x[0], x[1], x[2]});
  run.radius = start.radius;
  return run;
}

struct EndState {
  double coordination = 0.0, elastic_energy = 0.0;  // 2C/N; J
};

// Step 3: the same evaluation of both codes' end positions: pair and plate overlaps, Hertz
// energy (8/15) E* sqrt(R*) δ^{5/2} (E* = E/(2(1 − ν²)), R* = r for a plate).
EndState end_state(const PeerSetup& s, const PeerRun& run) {
  const double e_star = s.youngs_modulus / (2.0 * (1.0 - s.poisson_ratio * s.poisson_ratio));
  auto energy = [&](double r_star, double overlap) {
    return 8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(overlap, 2.5);
  };
  EndState out;
  const std::size_t n = run.radius.size();
  int contacts = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a) d2 += std::pow(run.position[i][a] - run.position[j][a], 2);
      const double overlap = run.radius[i] + run.radius[j] - std::sqrt(d2);
      if (overlap <= 0.0) continue;
      ++contacts;
      out.elastic_energy +=
          energy(run.radius[i] * run.radius[j] / (run.radius[i] + run.radius[j]), overlap);
    }
  const double t = s.steps * s.timestep;
  const AxisBox& b = s.start.spheres.box;
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      const double lo = b.lo[a] + s.plate_speed[a] * t, hi = b.hi[a] - s.plate_speed[a] * t;
      for (double gap : {run.position[i][a] - lo, hi - run.position[i][a]})
        if (run.radius[i] > gap) out.elastic_energy += energy(run.radius[i], run.radius[i] - gap);
    }
  out.coordination = 2.0 * contacts / double(n);
  return out;
}

Measurements compare(const PeerCase& c, const PeerSetup& s, const PeerRun& gw, const PeerRun& peer,
                     const std::filesystem::path& dir) {
  double axial = 0.0, lateral = 0.0;
  std::string csv =
      "strain,sigma_x_grainwave_MPa,sigma_y_grainwave_MPa,sigma_z_grainwave_MPa,"
      "sigma_x_peer_MPa,sigma_y_peer_MPa,sigma_z_peer_MPa\n";
  std::array<double, 3> g{}, p{};
  for (std::size_t k = 0; k < gw.step.size(); ++k) {
    const double t = gw.step[k] * s.timestep;
    g = plate_stress(s, gw.wall_force[k], t);
    p = plate_stress(s, peer.wall_force[k], t);
    axial = std::max(axial, std::abs(p[2] / g[2] - 1.0));
    lateral = std::max(lateral, std::abs((p[0] + p[1]) / (g[0] + g[1]) - 1.0));
    csv +=
        fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", c.strain_rate * t,
                    g[0] / 1e6, g[1] / 1e6, g[2] / 1e6, p[0] / 1e6, p[1] / 1e6, p[2] / 1e6);
  }
  common::write_file_atomically(dir / "curves.csv", csv);
  const EndState ge = end_state(s, gw), pe = end_state(s, peer);
  return {{"stress_difference_axial", axial},
          {"stress_difference_lateral", lateral},
          {"coordination_difference", std::abs(pe.coordination / ge.coordination - 1.0)},
          {"elastic_energy_difference", std::abs(pe.elastic_energy / ge.elastic_energy - 1.0)},
          {"axial_stress_end_MPa", g[2] / 1e6},
          {"peer_axial_stress_end_MPa", p[2] / 1e6},
          {"coordination_end", ge.coordination},
          {"peer_coordination_end", pe.coordination},
          {"elastic_energy_end_J", ge.elastic_energy},
          {"peer_elastic_energy_end_J", pe.elastic_energy},
          {"grainwave_seconds", gw.seconds},
          {"peer_seconds", peer.seconds},
          {"steps", double(s.steps)}};
}

PeerCase read_peer_case(const ConfigSection& c) {
  PeerCase p;
  p.peer = c.choice("peer", {"lammps", "liggghts"}) == "lammps" ? Peer::lammps : Peer::liggghts;
  p.spec = read_case(c.section("case"), CaseUse::suite);
  if (p.spec.source != CaseSpec::Source::generate || p.spec.bond_pairs)
    c.fail("case", "peer-comparison needs a generated, unbonded specimen (bonds: false)");
  if (p.spec.pair_law.index() != dem::PairLaw(dem::LawChoice<dem::HertzMindlinLaw>{}).index() ||
      p.spec.wall_law.index() != dem::WallLaw(dem::LawChoice<dem::HertzMindlinLaw>{}).index())
    c.fail("case", "peer-comparison needs hertz-mindlin for law and wall_law (the peers' law)");
  p.isotropic = c.choice("path", {"uniaxial-strain", "isotropic"}) == "isotropic";
  p.strain_rate = read_strain_rate(c, "strain_rate", Bounds::positive());
  p.until_strain = c.quantity("until_strain", Dimension::dimensionless, p.until_strain,
                              Bounds{0.0, 0.05, true, true});
  p.timestep = c.quantity("timestep", Dimension::time, p.timestep, Bounds::positive());
  p.samples = static_cast<int>(c.integer("samples", p.samples, 2, 10'000));
  return p;
}

}  // namespace

CaseKind peer_comparison_case_kind() {
  CaseKind kind;
  kind.name = "peer-comparison";
  kind.summary =
      "grainwave against LAMMPS or LIGGGHTS from one start state: plate stresses, "
      "coordination, elastic energy";
  kind.quantities = {"stress_difference_axial",
                     "stress_difference_lateral",
                     "coordination_difference",
                     "elastic_energy_difference",
                     "axial_stress_end_MPa",
                     "peer_axial_stress_end_MPa",
                     "coordination_end",
                     "peer_coordination_end",
                     "elastic_energy_end_J",
                     "peer_elastic_energy_end_J",
                     "grainwave_seconds",
                     "peer_seconds",
                     "steps"};
  kind.expected_seconds = 40.0;
  kind.warms_up = true;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const PeerCase p = read_peer_case(c);
    return [p](const CaseContext& ctx) -> Measurements {
      if (peer_executable(p.peer).empty()) {
        if (ctx.warm_up) return {};  // nothing to prepare for a case that will be skipped
        throw CaseSkipped(
            fmt::format("{} is not installed: skipped (Debian package {}; "
                        "scripts/setup --peers installs it)",
                        peer_name(p.peer), peer_package(p.peer)));
      }
      const lab::Specimen specimen = suite_specimen(p.spec, ctx);
      if (ctx.warm_up) return {};
      ctx.report("start state");
      const PeerSetup setup = peer_setup(p, start_state(p, specimen, ctx.threads));
      ctx.report("grainwave");
      const PeerRun gw = grainwave_run(p, setup, ctx.threads);
      ctx.report(peer_name(p.peer));
      const PeerRun peer = run_peer(p.peer, setup, ctx.out_dir / peer_name(p.peer));
      return compare(p, setup, gw, peer, ctx.out_dir);
    };
  };
  return kind;
}

}  // namespace grainwave::verification
