#pragma once
// The case file of `grainwave run` (YAML): a specimen, a contact law, a stress path, stages and
// numerics. Every key is read through ConfigSection (units, bounds, allowed values), so a bad
// file fails before anything runs, naming file, line and key. Example:
//
//   name: triaxial-5MPa
//   specimen:
//     source: generate            # generate | import
//     count: 4509
//     radius_min: 0.40 mm
//     radius_max: 0.60 mm
//     porosity: 0.39
//     aspect: 2
//     density: 3310 kg/m3
//     seed: 1
//     bond_gap_tolerance: 1e-6    # pairs with gap <= this x r_min are bonded
//     bonds: true                 # false: an unbonded pack (the law's unbonded state)
//     genesis: {stress: 0.1 MPa, friction: 0, tune_friction: false, compaction_stress: 3 MPa,
//               timestep_scale: 2, unbalanced_force_ratio: 0.01, floater_iterations: 2}
//   #  source: import, file: packing.txt (x y z r [vx vy vz [wx wy wz]] per line, SI),
//   #  density: 2650 kg/m3 (else the file header's), box: {lo: [..], hi: [..]} (else the
//   #  header's); an import defaults to bonds: false and platens: box (the plates start on the
//   #  box and carry the file's overlaps); platens: touching places them as after genesis (no
//   #  wall force at the start, the only placement for bonds: true)
//   law: {name: li-fjaer, s_t: 5 MPa}     # li-fjaer | hertz-mindlin | linear, + its parameters
//   wall_law: {name: hertz-mindlin}
//   path:
//     type: triaxial              # hydrostatic | triaxial | uniaxial-strain | general
//     stress: 5 MPa               # hydrostatic target / confining / initial stress
//     stress_rate: 500 MPa/s
//     strain_rate: 0.2 /s
//     until_strain: 0.015
//     cycles: [{at_strain: 0.004, unload_by: 3 MPa}]
//   stages: {every_strain: 0.001}  # or every_stress: 1 MPa; at_start: true (default for
//                                  # imports): also a stage before anything moves
//   numerics: {local_damping: 0.7, density_scaling: true, scaled_timestep: 1 us,
//              max_steps_per_segment: 50000000, stall_steps: 500000}  # the run budget
//   strain_slice: {nx: 20, nz: 40, radius_diameters: 2.5}  # Fig 16, per segment; nx: 0 = off
//   paraview: {every_stages: 1}    # particles and contacts per stage for ParaView (.pvd, .vtu);
//                                  # 0 = off; default 1 for grainwave run, 0 in a suite
//   probes:                        # dynamic probes at stages (verification/dynamic_probe.hpp)
//     every: 1                     # every n-th stage (the stage at a segment's end always)
//     from_segment: 0              # only in segments from this index on (1: a triaxial's loading)
//     axes: z                      # propagation axes, any of x, y, z (e.g. xyz)
//     shear_waves: true            # two S polarizations per axis besides P
//     p_frequency: 600 kHz
//     s_frequency: 400 kHz
//     strain_amplitude: 1e-5
//     quality_factor: 30
//     freeze_plasticity: true
//     background: auto             # subtract a silent twin's receiver drift: auto|always|never
//     reference_picker: first-peak  # the picker of Vp, Vs and the moduli columns
//     traces: true                 # write traces/<stage>_<P|S>_<axes>.csv
//     elastic_tangent: true        # the relaxed 6×6 stiffness too (lab/elastic_stiffness.hpp)
//     elastic_boundary_layer: 0 mm  # its clamped layer's depth; 0: 1.5 mean diameters
//
// A general path lists segments; each axis x, y, z is {stress: .., stress_rate: ..},
// {strain_rate: ..} or hold (plates still), with drive_axis, cycles and the stops until_strain /
// until_stress / past_peak_strain (drive axis), until_time (e.g. 2 ms), until_steps and
// until_quiet: {unbalanced_force_ratio: 1e-3} or {kinetic_energy_ratio: 1e-6} (kinetic over
// elastic energy); the first one met ends the segment. A relaxation stage, e.g.:
//     - {name: settle, x: hold, y: hold, z: hold, until_quiet: {unbalanced_force_ratio: 1e-3},
//        until_time: 5 ms}
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lab/elastic_stiffness.hpp"
#include "lab/genesis.hpp"
#include "lab/stress_path.hpp"
#include "verification/config.hpp"
#include "verification/dynamic_probe.hpp"
#include "verification/sphere_file.hpp"

namespace grainwave::verification {

struct CaseSpec {
  std::string name;
  std::string file;
  // Specimen.
  enum class Source { generate, import } source = Source::generate;
  lab::GenesisParams genesis;
  std::string import_file;               // resolved relative to the case file
  std::optional<AxisBox> import_box;     // else from the file header or the spheres
  std::optional<double> import_density;  // else the file header's, else 3310 kg/m³
  // specimen.platens: touching (genesis: no wall force at the start) or box (the specimen's box:
  // an imported packing keeps the stresses it was left at). Default: box for unbonded imports.
  lab::PlatenPlacement platens = lab::PlatenPlacement::touching;
  // Laws.
  dem::PairLaw pair_law;
  dem::WallLaw wall_law;
  double bond_gap_tolerance = 1e-6;  // specimen.bond_gap_tolerance: bond gap / smallest radius
  bool bond_pairs = true;            // specimen.bonds: false leaves the pack unbonded
  // Path.
  std::string path_type;
  std::vector<lab::Segment> segments;
  double confining_stress = 0.0;  // σ_h for E_50 / ν_50 (triaxial)
  lab::StageRule stages;
  lab::PathControls path_controls;
  // numerics.max_steps_per_segment (grainwave run --max-steps overrides it): every segment's
  // budget; numerics.stall_steps is path_controls.stall_steps.
  std::int64_t max_steps_per_segment = 50'000'000;
  // Numerics.
  double local_damping = 0.7;
  bool density_scaling = true;
  double scaled_timestep = 1e-6;
  double moduli_strain_window = 5e-4;  // half window of the local fits in strain
  double moduli_stress_window = 1e6;   // half window in stress (eq 21)
  // The strain the static moduli are fitted on (numerics.strain_measure): the interior gauge of
  // lab/strain_gauge.hpp (default; the elements at least gauge_margin_diameters mean diameters
  // inside every plate), or the plate positions. Both are recorded when the interior allows.
  enum class StrainMeasure { interior, plates } strain_measure = StrainMeasure::interior;
  double gauge_margin_diameters = 2.0;
  int strain_measure_line = 1;        // where it is (or would be) set, for run-time errors
  bool strain_measure_given = false;  // in the file, not the default
  // Dynamic probes: none when probe_every == 0; only at stages of segments >= probe_from_segment
  // (e.g. 1: the triaxial loading, not the hydrostatic approach to its confinement).
  int probe_every = 0;
  int probe_from_segment = 0;
  int probe_line = 1;  // the probes section's line, for run-time refusals
  DynamicProbeOptions probe;
  signal::Method reference_picker = signal::Method::first_peak;
  bool write_probe_traces = true;
  // At every probed stage also the relaxed elastic stiffness (lab/elastic_stiffness.hpp): the
  // reference the wave and static moduli are compared with (probes: {elastic_tangent: false}
  // skips it).
  bool elastic_tangent = true;
  lab::StiffnessOptions stiffness;
  // Fig 16 strain slice at each segment end (strain_slice: {nx, nz, radius_diameters}); nx 0: off.
  int strain_slice_nx = 20, strain_slice_nz = 40;
  double strain_slice_radius_diameters = 2.5;  // averaging radius in mean element diameters
  // ParaView files of the particles and the contact network (verification/paraview_output.hpp)
  // at every paraview_every-th stage and at each segment's end; 0: none.
  int paraview_every = 1;
  // control: elastic — run the same path with the law's plasticity frozen beside the case, and
  // report each static/dynamic ratio raw and normalised by it (verification/elastic_control.hpp).
  enum class Control { none, elastic } control = Control::none;
  int control_line = 1;
  std::uint64_t specimen_hash = 0;   // of everything that makes the specimen
  std::string specimen_description;  // the canonical text behind the hash
};

// The platens when a case file has no wall_law (and the parameters a `wall_law: {name: linear}`
// leaves out): a frictionless linear law whose compliance is negligible against the specimen's.
// Why linear and this stiffness: a Hertz–Mindlin plate of the grains' E = 10 GPa carries 5 N at
// an overlap of ~10 µm (tangent ~7e5 N/m) against ~0.7 µm and ~1e7 N/m between bonded grains at
// 5 MPa, and even at E = 200 GPa its tangent (~5e6 N/m) stays below the grains'; a linear plate
// at 1e8 N/m is ≥ 5× the grain contacts' tangent (0.7–2.1e7 N/m for the Li–Fjær grains of
// 0.4–0.6 mm from 1 to 30 MPa, ~5e6 N/m for Hertz–Mindlin quartz), so the plates' approach is
// ≤ 0.05 µm per newton. Stiffer still would shorten the true-mass time step of the wave probes
// (the wall contact adds to the stiffness of the spheres touching it).
// For other grains than 0.4–0.6 mm it scales with their size (grain_size_ratio).
inline constexpr double kStiffPlatenStiffness = 1e8;  // N/m, at the default grains
dem::WallLaw stiff_platen(double size_ratio = 1.0);

// The nominal mean radius of the grains genesis makes over that of its defaults (0.4–0.6 mm),
// which the defaults of stiffnesses (N/m) and time steps (s) were chosen for. A specimen of
// other grains is the same mechanical problem scaled in size: contact stiffnesses at equal
// moduli and stresses go as the size (k ~ E r), and so do the critical time steps
// (sqrt(m / k) ~ r sqrt(rho / E)). Defaults that stayed fixed made a 2–3 um specimen fail
// genesis (issue 25). 1 for imports, whose grains are known only when the file is read.
double grain_size_ratio(const lab::GenesisParams& g);

// Whether a segment's axis is stress-controlled (servo) rather than strain-controlled.
inline bool stress_axis(const lab::Segment& s, int axis) {
  return s.axes[axis].mode == lab::AxisMode::stress;
}

// A strain rate: "0.2 /s", "0.2/s", "2e-4 /ms", "1 %/min"; a bare number is refused; ConfigError if
// it is not one or is outside `bounds`.
double read_strain_rate(const ConfigSection& s, const std::string& key, Bounds bounds);

// Throws ConfigError (file, line, key) for any bad entry, SphereFileError for a bad import.
// Where a case runs: on its own (grainwave run) or as a suite's case, which changes defaults
// that would multiply disk use over a suite's many cases (paraview: off in a suite).
enum class CaseUse { run, suite };

CaseSpec read_case(const ConfigSection& root, CaseUse use = CaseUse::run);
CaseSpec read_case_file(const std::string& path);

// The path types and law names a case accepts (for messages and help).
std::vector<std::string> path_types();

// Why `name` cannot name a case's folder in a results folder, or "" if it can: 1–100 characters
// of A–Z a–z 0–9 . _ -, not starting with '.' or '-', and none of the results folder's own
// entries (report, specimens, checks.json, manifest.json).
std::string case_name_problem(const std::string& name);

}  // namespace grainwave::verification
