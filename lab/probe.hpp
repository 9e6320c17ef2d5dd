#pragma once
// Dynamic probes: numerical transducers inside the specimen (Li & Fjær 2012 §3; docs/theory.md
// §1.7, §6.2, §6.7, §7.1) and the elastic tangent check.
//
// A probe is non-destructive: it snapshots the simulation, holds every wall where it is (velocity
// 0), settles the specimen with quasi-static damping and true masses, switches to dynamic mode
// (local damping α = tanh(π / (2Q)) from a target Q, true masses, never density scaling, a fixed
// Δt of at least steps_per_period steps per period of each pulse and at most the critical step,
// the freeze_plasticity control on where the pair law has plastic increments), fires one
// single-cycle sine velocity pulse per direction and records the source velocity and the receiver's
// mean velocity at every step, then restores the snapshot: the loading path is bitwise the same
// with and without probes. Picking is not done here (the engine records raw traces;
// verification/dynamic_probe.hpp calls the signal module).
//
// Transducers: all elements whose centres lie in two slabs normal to the propagation axis (the
// transmitter and the receiver), inside the specimen, and farther than lateral_margin from the
// lateral walls. Travel distance = distance between the two groups' centroid planes.
//
// Pulse: v(t) = v0 sin(2π f t) for 0 <= t <= 1/f on the transmitter (along the axis for P, along
// one of the two transverse axes for S), then released. The amplitude comes from a strain
// amplitude ε over one mean element diameter d̄: the transmitter's largest displacement 2 v0/ω is
// ε d̄, so v0 = ε d̄ π f. Because the wave strain v0/V = ε π d̄/λ is below ε for any wavelength
// λ > π d̄, the default ε = 1e-5 keeps contact deformations ~1e-2 of the static overlaps (δ/2r ~
// 1e-3) while the pulse stays ~100 times above the residual motion of a settled specimen:
// nothing slips or yields. Each trace reports the slip work and contact losses it caused.
//
// Background: near failure a held specimen keeps moving (bonds keep breaking, the settle does not
// reach its force ratio) and the receiver's own drift can exceed the onset level before any wave
// arrives, which ends the record early and makes every picker fire on the drift. A silent twin —
// a copy of the held state stepped in lockstep without the pulse — records that motion, and the
// trace is the difference, sample by sample (the pulse is small: superposition holds). The two S
// pulses of an axis share one twin (same held state, same hold of the transmitter). On a settled
// stage the settle's drift criterion (settle_quiet_steps) makes the twin unnecessary.
//
// Conventions: SI units; compression positive; times of trace samples are (k + ½) Δt from the
// pulse start (the leapfrog velocities are half-step values), the same for source and receiver.
#include <array>
#include <cstdint>
#include <vector>

#include "dem/engine/simulation.hpp"

namespace grainwave::lab {

struct TransducerOptions {
  int axis = 2;  // propagation axis: 0 = x, 1 = y, 2 = z
  // Slab centres as fractions of the wall-box length along the axis (0 = low wall).
  double transmitter_position = 0.25;
  double receiver_position = 0.75;
  double slab_thickness = 0.0;  // m; 0: two mean element diameters (docs/theory.md §6.7)
  double lateral_margin = 0.0;  // m from the lateral walls; 0: one mean element diameter
  // Per global axis (x, y, z): a margin >= 0 here replaces lateral_margin for the walls of that
  // axis (e.g. a plane shear wave in a block wide along its polarization only).
  std::array<double, 3> axis_margin{-1.0, -1.0, -1.0};
  // Per global axis, for the receiver only (>= 0 replaces the margin above): a receiver confined
  // to the middle of a wide transmitter (a plane wave whose edge diffraction arrives late).
  std::array<double, 3> receiver_axis_margin{-1.0, -1.0, -1.0};
};

struct Transducers {
  int axis = 2;
  std::vector<std::int32_t> transmitter, receiver;  // particle ids
  double transmitter_plane = 0.0;                   // centroid coordinates along the axis (m)
  double receiver_plane = 0.0;
  // The travel distance: from the transmitter's front face (its element centre nearest the
  // receiver) to the receiver's centroid plane. A thick, rigidly driven transmitter radiates from
  // its front face: on an FCC lattice at f/f_c = 0.6 with 3-plane slabs 18 planes apart the
  // cross-spectrum phase velocity matches the exact dispersion within 0.4 % with this distance
  // and is 6.3 % high with the centroid one (lattice suite, fcc-p-wave-probe-regime).
  double distance = 0.0;
  double front_distance = 0.0;     // the same (m), kept under its own name for the headers
  double centroid_distance = 0.0;  // |receiver_plane − transmitter_plane| (m), for the record
};

// The transducer groups of the current configuration. std::invalid_argument naming the option if
// the slabs overlap, leave the specimen or hold no element.
Transducers make_transducers(const dem::Simulation& sim, const TransducerOptions& options);

// One pulse: propagation axis and polarization axis (equal for P).
struct PulseDirection {
  int axis = 2;
  int polarization = 2;
  bool is_p() const { return axis == polarization; }
};

enum class BackgroundSubtraction : std::uint8_t {
  automatic,  // when the settle missed settle_force_ratio or the receiver drifts at the held
              // state faster than background_fraction of the pulse amplitude
  always,
  never
};

struct ProbeOptions {
  std::vector<int> axes{2};         // every axis gets a P and two S (both polarizations) pulses
  bool compressional_waves = true;  // the P pulse of every axis
  bool shear_waves = true;
  int shear_polarization = -1;    // >= 0: only the S pulse polarized along this axis
  TransducerOptions transducers;  // its axis is replaced by each entry of `axes`
  double p_frequency = 600e3;     // Hz (the paper)
  double s_frequency = 400e3;     // Hz (the paper)
  double strain_amplitude = 1e-5;
  // Target quality factor of the dynamic phase (docs/theory.md §6.2: Q = 20–50 for dry sandstone at
  // ultrasonic frequencies); α = tanh(π / (2Q)). <= 0: no damping (α = 0).
  double quality_factor = 30.0;
  bool freeze_plasticity = true;  // where the pair law has the switch
  int steps_per_period = 20;      // at least, of each pulse's frequency (docs/theory.md §7.1)
  // Settling before the snapshot of the held stage: local damping, true masses, automatic Δt,
  // until the unbalanced-force ratio is below settle_force_ratio (checked every 10 steps).
  double settle_damping = 0.7;
  int settle_min_steps = 20;
  int settle_max_steps = 4000;
  double settle_force_ratio = 1e-4;
  // With automatic background subtraction, the settle goes on for up to this many steps past the
  // force ratio until every receiver drifts along every pulse polarization by at most
  // background_fraction of that pulse's amplitude (the twin's criterion): on a settled stage a
  // few dozen steps spare the silent twin, which costs as many steps as the record it serves.
  int settle_quiet_steps = 400;
  // Record length: until record_factor × the receiver's onset time + 2 pulse periods, where the
  // onset is when the receiver first reaches onset_fraction of v0; at most max_record_steps.
  double record_factor = 3.0;
  // 1 %: twice the drift a quiet receiver may have (background_fraction); at 5 % the P arrival
  // of the default specimen at 5 MPa (peak ~5 % of v0 at 13 mm) was missed, and the record ran
  // to the min_velocity bound (1598 instead of 240 steps).
  double onset_fraction = 0.01;
  // Nor longer than the record of a wave arriving at min_velocity (m/s: far below the S velocity
  // of any bonded or stressed packing, ~1000 m/s in the paper's specimen), which bounds the cost
  // when the arrival stays below onset_fraction (strong attenuation at low stress).
  double min_velocity = 300.0;
  int max_record_steps = 40000;
  bool track_slip = true;  // energy bookkeeping during the record (slip work), ~10 % cost
  BackgroundSubtraction subtract_background = BackgroundSubtraction::automatic;
  double background_fraction = 0.005;  // automatic: receiver drift / v0 above which to subtract
};

// The raw record of one pulse.
struct ProbeTrace {
  PulseDirection direction;
  double frequency = 0.0;  // Hz
  double amplitude = 0.0;  // v0 (m/s)
  double dt = 0.0;         // sample interval = time step (s)
  double distance = 0.0;   // travel distance: transmitter front face to receiver centroid (m)
  double front_distance = 0.0;
  double centroid_distance = 0.0;  // between the two slabs' centroid planes (m)
  std::vector<double> source;      // prescribed transmitter velocity along the polarization (m/s)
  // The transmitter's actual mean velocity along the polarization (m/s): the prescribed pulse,
  // then its free motion once released (the lattice's dispersive tail and the back wall's echo
  // pass through it). Minus the silent twin's where background_subtracted.
  std::vector<double> transmitter;
  std::vector<double> receiver;  // receiver mean velocity along the polarization (m/s), minus
                                 // the silent twin's where background_subtracted
  // Receiver mean velocity along the other two axes (cross-talk, mode conversion).
  std::vector<double> receiver_cross_a, receiver_cross_b;
  // The silent twin's receiver velocity along the polarization (m/s), subtracted from
  // `receiver` (and its cross components from theirs); empty when not subtracted.
  bool background_subtracted = false;
  std::vector<double> receiver_background;
  double onset_time = 0.0;  // s; NaN if the receiver never reached onset_fraction of v0
  // Non-destructiveness / linearity diagnostics of the pulse.
  double slip_work = 0.0;  // Coulomb slip energy dissipated during the record (J)
  int contacts_before = 0, contacts_after = 0;
  double peak_receiver_velocity = 0.0;  // max |receiver| (m/s)
};

struct ProbeResult {
  std::vector<Transducers> transducers;  // one per axis, order of options.axes
  // Per axis: P (if compressional_waves), then S along (axis+1)%3, (axis+2)%3 (if shear_waves).
  std::vector<ProbeTrace> traces;
  double local_damping = 0.0;  // α of the dynamic phase
  double quality_factor = 0.0;
  double timestep = 0.0;           // the shortest Δt of the dynamic phase (s); per pulse: trace dt
  double critical_timestep = 0.0;  // automatic (true-mass) Δt at the held stage (s)
  int settle_steps = 0;
  double settle_force_ratio = 0.0;   // unbalanced-force ratio after settling
  bool settle_quiet = true;          // the receivers met the drift criterion after settling
  int silent_twin_steps = 0;         // engine steps of the silent twins (background subtraction)
  double background_velocity = 0.0;  // RMS particle speed after settling (m/s): the noise
  double density = 0.0;              // specimen density: true particle mass / box volume
  // Wall-to-wall size of the box at the held stage (m): the plates hold the displacement normal
  // to them, so an S wave polarized along x travels in a guide of width box_size[0].
  std::array<double, 3> box_size{};
  bool plasticity_frozen = false;  // the pair law has plastic increments, and they were frozen
};

// Fires the probes and restores the simulation to its state at the call (bitwise: same
// state_hash()). Throws std::invalid_argument for bad options, SimulationFailure from the engine
// (the simulation is restored before rethrowing).
ProbeResult probe(dem::Simulation& sim, const ProbeOptions& options = {});

// Mean element diameter and specimen density (true masses over the wall-box volume).
double mean_diameter(const dem::Simulation& sim);
double specimen_density(const dem::Simulation& sim);

// α = tanh(π / (2Q)) (docs/theory.md §6.2); 0 for Q <= 0 or infinite.
double local_damping_for_quality(double quality_factor);

// Elastic tangent check (docs/theory.md §1.7): at the same stage, a tiny static strain increment
// along `axis` with every wall held and plasticity frozen, relaxed to equilibrium; the tangent
// stiffnesses are the wall-stress increments over the strain increment of the particles' own
// affine fit (interior elements only, so wall-contact compliance does not enter). For the P-wave
// axis this is the uniaxial-strain modulus C_aa, the long-wavelength limit of ρ V_p² (eq 23).
struct TangentOptions {
  int axis = 2;
  double strain_increment = 1e-5;  // compression > 0
  int load_steps = 200;            // the walls move during this many steps
  double damping = 0.7;
  int relax_min_steps = 200;
  int relax_max_steps = 20000;
  double relax_force_ratio = 1e-5;
  bool freeze_plasticity = true;
  double interior_margin = 0.0;  // m from every wall for the strain fit; 0: 1.5 mean diameters
};
struct TangentResult {
  int axis = 2;
  double strain = 0.0;                       // affine-fit strain increment along the axis
  double wall_strain = 0.0;                  // from the plate positions (includes wall contacts)
  std::array<double, 3> stress_increment{};  // wall-stress increments of the three axes (Pa)
  std::array<double, 3> stiffness{};         // stress_increment / strain: C_aa, and C_ba for b != a
  int relax_steps = 0;
  double force_ratio = 0.0;
};
// Restores the simulation afterwards (same state_hash()).
TangentResult elastic_tangent(dem::Simulation& sim, const TangentOptions& options = {});

}  // namespace grainwave::lab
