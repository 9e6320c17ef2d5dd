#pragma once
// Specimen genesis (Li & Fjær 2012 §2; docs/theory.md §1.5, §6.5): a bonded-sphere specimen made
// the way the paper made it.
//
//   1. radii uniform in [r_min, r_max]; the square cuboid box (z = long axis, aspect × lateral)
//      follows from the count and the target porosity: N (4/3)π⟨r³⟩ = (1 − φ) V;
//   2. random non-overlapping placement at reduced size (radius factor `initial_radius_factor`);
//   3. radius expansion in stages, each relaxed with local damping, into a box enlarged so that
//      the solid fraction stays below jamming (`expansion_solid_fraction`);
//   4. the isotropic stress σ_0 (0.1 MPa) installed by servo-controlled walls with the linear law,
//      in two steps: the packing is jammed at `compaction_stress` (3 MPa) and then unloaded to
//      σ_0. A frictionless packing creeps towards jamming very slowly under σ_0 alone (its
//      overlaps, ~1e-4 r, leave it at the edge of jamming: 208 000 steps left the 4509-element
//      specimen at porosity 0.401 and unbalanced-force ratio 0.03); at 30 σ_0 it jams ~10×
//      sooner, and unloading a jammed frictionless packing is elastic, so σ_0 is then reached in
//      a few thousand steps (compaction_stress <= stress: σ_0 alone, the literal recipe). Only
//      a frictionless packing is compacted: a frictional one jams at σ_0 at once;
//   5. porosity: with zero friction a random packing jams near φ ≈ 0.36, below the paper's 0.39,
//      so with `tune_friction` the packing is first made with friction `friction` and the
//      friction is then lowered step by step (each step re-equilibrated at σ_0) until the
//      porosity is within `porosity_band` above the target (the "friction tuning" used by YADE
//      and PFC users); without it the packing uses `friction` throughout (0: the literal recipe);
//   6. floaters (fewer than 3 load-bearing contacts) reduced: each is enlarged just enough to
//      touch the nearest surfaces it lacks for 4 contacts (a frictionless sphere needs 4 to be
//      held; at most `floater_growth` × its radius) and the packing re-equilibrated at σ_0,
//      `floater_iterations` times;
//   7. relaxation until every wall is within 1 % of σ_0 and the unbalanced-force ratio is below
//      `unbalanced_force_ratio`.
// Equilibrium does not depend on the masses, so every phase runs with density scaling
// (docs/theory.md §7.3) to `timestep_scale` × the true-mass step (1: true masses). Much above 3 the
// scaled masses, updated every few tens of steps, lag the contacts a sphere gains while the
// packing closes, and it can be shot through a wall.
// make_bonded_simulation() then switches to the chosen contact law: walls placed just touching
// the outermost spheres and every touching pair bonded with u_n,p := u_n, so that every force is
// zero at that moment.
//
// Deterministic from the seed: the random numbers come from std::mt19937_64 mapped to [0, 1) by
// hand (not std::uniform_real_distribution, whose output differs between standard libraries),
// and the engine is bitwise reproducible for any thread count.
// Units SI; compression positive.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/engine/simulation.hpp"

namespace grainwave::lab {

struct GenesisParams {
  int count = 4509;
  double radius_min = 0.40e-3;  // m
  double radius_max = 0.60e-3;  // m
  double porosity = 0.39;       // target apparent porosity of the box
  double aspect = 2.0;          // z length / lateral side
  double density = 3310.0;      // element density (kg/m³)
  std::uint64_t seed = 1;
  // Packing.
  double stress = 0.1e6;  // σ_0 installed by the servo (Pa)
  // > stress: the packing is first jammed at this stress, then unloaded to σ_0 (see above).
  double compaction_stress = 3e6;
  double normal_stiffness = 2e6;  // linear law k_n (N/m); k_s = shear_ratio k_n
  double shear_ratio = 1.0;
  double friction = 0.0;  // packing friction (the start value when tuning)
  bool tune_friction = false;
  double friction_step = 0.7;    // friction multiplier between tuning steps
  double porosity_band = 0.005;  // tuning stops at porosity ≤ target + band
  double initial_radius_factor = 0.5;
  int expansion_stages = 8;
  double expansion_solid_fraction = 0.50;  // solid fraction reached by the radius expansion
  double local_damping = 0.7;
  // > 1: density scaling (docs/theory.md §7.3) to this × the true-mass starting step (see above).
  double timestep_scale = 2.0;
  double unbalanced_force_ratio = 1e-2;  // equilibrium criterion (with walls within 1 % of σ_0)
  double wall_step_fraction = 2e-4;      // servo speed cap: this × r_min per step
  int floater_iterations = 2;
  double floater_growth = 0.10;  // largest relative radius increase of a floater per iteration
  std::int64_t max_steps_per_phase = 400000;
  int threads = 0;
  // Called after every equilibration with a line saying where genesis is (for long runs).
  std::function<void(const std::string&)> progress;
};

// What genesis reports (docs/theory.md §1.5 "genesis statistics").
struct GenesisStats {
  double porosity = 0.0;                 // 1 − V_solid / V_box at σ_0
  double coordination = 0.0;             // 2C/N, load-bearing pair contacts at σ_0
  double mechanical_coordination = 0.0;  // contacts per non-rattler (pairs + walls)
  int floaters = 0;                      // particles with < 3 load-bearing contacts, at the end
  int floaters_before_reduction = 0;
  double locked_in_stress = 0.0;  // mean Love–Weber stress of the packing at σ_0 (Pa)
  dem::Vec3 wall_stress = dem::Vec3::Zero();  // per axis, at the end of genesis (Pa)
  double unbalanced_force_ratio = 0.0;
  double friction_used = 0.0;  // packing friction at the end of tuning
  std::int64_t steps = 0;      // engine steps of the whole genesis, and by phase:
  std::int64_t expansion_steps = 0, compaction_steps = 0, isotropic_stress_steps = 0,
               friction_tuning_steps = 0, floater_steps = 0;
  dem::Vec3 size = dem::Vec3::Zero();  // box edge lengths at σ_0 (m)
};

// Where make_bonded_simulation() puts the platens.
enum class PlatenPlacement : std::uint8_t {
  touching,  // just touching the outermost spheres: no wall force at the start (genesis)
  box,       // on the specimen's box: the overlaps there load the plates from step 0 (imports)
};

struct Specimen {
  std::vector<double> radius;       // by particle id (m)
  std::vector<dem::Vec3> position;  // by particle id (m)
  std::vector<dem::Vec3> velocity;  // by particle id (m/s); empty: at rest
  std::vector<dem::Vec3> spin;      // by particle id (rad/s); empty: at rest
  double density = 3310.0;          // kg/m³
  dem::Box box;                     // wall box at the end of genesis, or the imported file's
  PlatenPlacement platens = PlatenPlacement::touching;
  GenesisStats stats;
};

// Box edge lengths (lateral, lateral, axial) for N spheres with radii uniform in
// [r_min, r_max] at porosity φ: N (4/3)π⟨r³⟩ = (1 − φ) aspect L³ (docs/theory.md §2.3).
dem::Vec3 specimen_size(int count, double radius_min, double radius_max, double porosity,
                        double aspect);

// Everything that makes a generated specimen (%.17g) with the generator's version, e.g.
// "genesis-v2 count=4509 ...": the key of the specimen cache. The version changes whenever the
// algorithm does, so that no cache hands out a specimen made another way.
std::string genesis_description(const GenesisParams& params);

// Throws std::invalid_argument naming the bad parameter; std::runtime_error if a phase does not
// converge within max_steps_per_phase (naming the phase and the residual).
Specimen generate_specimen(const GenesisParams& params);

// 1 − Σ(4/3)π r³ / V_box.
double porosity(const std::vector<double>& radius, const dem::Box& box);

// Particles with fewer than `min_contacts` load-bearing contacts (pairs and walls), by id.
std::vector<std::int32_t> floaters(const dem::Simulation& sim, int min_contacts = 3);

// The specimen as a simulation with the chosen laws: walls placed as specimen.platens says
// (touching: just touching the outermost spheres, so that no wall force remains; box: on the
// specimen's box, with the forces of their overlaps evaluated at once, so that wall_stresses()
// gives the imported state's stresses before the first step), the specimen's velocities and
// spins, and, if the pair law has a bond() hook and gap_tolerance >= 0, every pair with gap ≤
// gap_tolerance (m) bonded at zero force. Returns the number of bonds in `bonds`. Bonding at zero
// force against loaded plates would leave the plates unbalanced: std::invalid_argument.
dem::Simulation make_bonded_simulation(const Specimen& specimen, const dem::PairLaw& pair_law,
                                       const dem::WallLaw& wall_law, double gap_tolerance,
                                       int* bonds, double skin = 0.0);

}  // namespace grainwave::lab
