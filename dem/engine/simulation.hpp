#pragma once
// The DEM engine: spheres between six rigid axis-aligned walls (docs/theory.md §6, §7).
//
//   Model       what does not change during a run: radii and densities (by particle id), the
//               box the walls start on, which walls exist, the pair and wall contact laws, the
//               neighbour skin.
//   State       what does: positions, velocities, spins, forces, the neighbour/contact lists with
//               each contact's law history, walls, time step, controls, energy accumulators.
//   Simulation  owns one Model and one State and advances them.
//
// Conventions: SI units. Compressive stress and strain are positive in every output (wall
// stresses, Love–Weber stress, strains from plate positions). Particle ids are 0..N−1 in the
// order of Model::radius; they never change, while the storage order (index) is re-sorted
// spatially at neighbour rebuilds — address particles by id through this API.
//
// One step (leapfrog, velocities half a step behind positions):
//   1. neighbour rebuild if any particle moved more than skin/2 since the last one (or a wall
//      and a particle together moved more than the skin);
//   2. contact forces at x_n from v_{n−½}, ω_{n−½}, computed per contact (OpenMP), then
//      gathered per particle in a fixed order: results are bitwise identical for any thread
//      count;
//   3. wall forces, servo velocities (docs/theory.md §6.4);
//   4. Cundall local damping with the on-step velocity estimate, v_{n+½}, x_{n+1} (§6.1–6.2);
//   5. walls move; time advances; the critical time step is re-estimated periodically (§6.3).
// A numerical failure (non-finite value, a particle through a wall, time step collapse) throws
// SimulationFailure naming step, time, particle and contact; the state is then that of the
// failing step.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

#include "common/byte_stream.hpp"
#include "dem/contact/contact_law.hpp"
#include "dem/contact/law_registry.hpp"
#include "dem/engine/crack_log.hpp"
#include "dem/engine/kernel_choice.hpp"
#include "dem/engine/team_governor.hpp"

namespace grainwave::dem {

// The six walls; wall w bounds axis w/2, at the low side for even w.
enum class Wall : int { x_min = 0, x_max = 1, y_min = 2, y_max = 3, z_min = 4, z_max = 5 };
inline constexpr int kWallCount = 6;

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
};

struct Model {
  std::vector<double> radius;   // by particle id (m)
  std::vector<double> density;  // by particle id (kg/m³); solid spheres, I = 2/5 m r²
  Box box;                      // initial wall positions
  std::array<bool, kWallCount> wall_present{true, true, true, true, true, true};
  PairLaw pair_law = LawChoice<HertzMindlinLaw>{};
  // Default wall law: Hertz–Mindlin, frictionless, undamped (E = 10 GPa, ν = 0.2).
  WallLaw wall_law = LawChoice<HertzMindlinLaw>{};
  double skin = 1e-4;  // Verlet skin (m)
  // Size the time step and the scaled masses of a body near a wall as if it touched it, with the
  // wall law's onset stiffness (LinearLaw::onset_stiffness): needed for plates far stiffer than
  // the grain contacts; off where every body is already sized for the wall's stiffness (specimen
  // genesis: its vessel has the packing law's stiffness).
  bool size_for_wall_onset = true;

  std::size_t size() const { return radius.size(); }
  // Hash of everything above; a snapshot only restores into a model with the same hash.
  std::uint64_t hash() const;
  // Throws std::invalid_argument naming the first bad entry.
  void validate() const;
};

enum class WallMode : std::uint8_t { velocity = 0, servo = 1 };

struct WallControl {
  WallMode mode = WallMode::velocity;
  double velocity = 0.0;       // along +axis (m/s); set by the servo in servo mode
  double target_stress = 0.0;  // servo: required stress (Pa, compression > 0)
  double relaxation = 0.5;     // servo: α_s < 1 (docs/theory.md §6.4)
  double max_velocity = 1.0;   // servo: |velocity| never exceeds this (m/s)
};

// Switchable at any step (they are part of the State, so snapshots carry them).
struct Controls {
  double local_damping = 0.0;    // Cundall α (0.7 quasi-static, 0 for wave probes)
  double fixed_timestep = 0.0;   // > 0: use this Δt; 0: automatic
  double timestep_safety = 0.5;  // automatic Δt = safety × min_i,w sqrt(2 m_i / K_i,w)
  int timestep_interval = 50;    // steps between automatic re-estimates
  double min_timestep = 0.0;     // automatic Δt below this is a failure (0: 1e-4 × first Δt)
  // Density scaling (quasi-static only, docs/theory.md §7.3): Δt = scaled_timestep and every body
  // whose own critical step is shorter gets the mass (and inertia) that makes it
  // scaled_timestep / timestep_safety. Off restores the true masses.
  bool density_scaling = false;
  double scaled_timestep = 0.0;
  bool track_energy = true;  // energy budget every step (costs ~10 %)
  // No plastic increments in the laws that have them (Li–Fjær eqs 3, 7 and 8a's h_p), as their
  // own freeze_plasticity parameter would: elastic wave probes, while the Model stays as it was
  // built (Simulation::plasticity_can_freeze()).
  bool freeze_plasticity = false;
};

// Energies at the last force evaluation (J); dissipation and work are cumulative.
struct EnergyBudget {
  double kinetic = 0.0;        // translational + rotational, on-step velocities
  double elastic = 0.0;        // stored in contacts (laws with elastic_energy())
  double damping = 0.0;        // dissipated by local damping
  double friction = 0.0;       // dissipated by Coulomb slip
  double viscous = 0.0;        // dissipated by contact dashpots
  double plastic = 0.0;        // dissipated on plastic displacements (laws that report it)
  double bond_failure = 0.0;   // stored energy released as bonds fail (laws that report it)
  double boundary_work = 0.0;  // done by the walls on the particles
  // Kinetic energy the density scaling added (or took) when it changed masses and inertias at
  // the bodies' velocities: ½ Δm |v|² + ½ ΔI |ω|², no work done for it.
  double mass_scaling = 0.0;
};

// A particle group (for probes: transmitter, receiver).
struct GroupState {
  std::vector<std::int32_t> ids;
  bool prescribed = false;
  Vec3 velocity = Vec3::Zero();
};

// Per-chunk partial sums of the contact pass (energy bookkeeping).
struct ChunkSums {
  double elastic = 0, friction = 0, viscous = 0, plastic = 0, bond_failure = 0;
  ChunkSums& operator+=(const ChunkSums& o) {
    elastic += o.elastic, friction += o.friction, viscous += o.viscous, plastic += o.plastic;
    bond_failure += o.bond_failure;
    return *this;
  }
};

// One chunk's share of the integration (particle_step_scalar or particle_step_batch).
struct ChunkMotion {
  double kinetic = 0.0;    // with energies, in particle order
  double damping = 0.0;    // −(work of the local damping), with energies
  double max_disp2 = 0.0;  // max |x − x_ref|² (x_ref: at the last neighbour rebuild)
  int bad = 0;             // the first particle with a non-finite x, v or ω (none: the count)
  int escaped = 0;         // the first particle outside the walls (none: the count)
};

// Contact list storage: one slot per neighbour pair (i < j by index), CSR by i.
template <class L>
struct HistoryArray {
  using Law = L;
  std::vector<typename L::History> history;
};
template <class V>
struct HistoryVariantOf;
template <class... C>
struct HistoryVariantOf<std::variant<C...>> {
  using type = std::variant<HistoryArray<typename C::Law>...>;
};

struct State {
  // --- particles, in storage order --------------------------------------------------------
  std::vector<std::int32_t> id;                // stable id of the particle at each index
  std::vector<std::int32_t> index_of;          // index of each id
  std::vector<Vec3> position, velocity, spin;  // x_n, v_{n−½}, ω_{n−½} (after a step: n+1)
  std::vector<Vec3> force, torque;             // contact resultants of the last step
  std::vector<Vec3> reference_position;        // at the last neighbour rebuild
  std::vector<double> radius, mass, inverse_mass, inverse_inertia;
  std::vector<std::uint16_t> group_of;  // prescribed group + 1, or 0
  // --- pair contacts ------------------------------------------------------------------------
  std::vector<std::int32_t> pair_start;   // N+1
  std::vector<std::int32_t> pair_j;       // partner index of each slot
  std::vector<std::uint8_t> pair_active;  // in contact (or bonded)
  std::vector<double> pair_overlap;       // u_n at the last evaluation
  HistoryVariantOf<PairLaw>::type pair_history;
  std::vector<std::int32_t> incoming_start;  // N+1: slots whose j is this particle
  std::vector<std::int32_t> incoming_slot;
  // --- wall contacts (candidates within the skin), CSR by particle ----------------------
  std::vector<std::int32_t> wall_start;  // N+1
  std::vector<std::uint8_t> wall_of;     // which wall
  std::vector<std::uint8_t> wall_active;
  std::vector<double> wall_overlap;
  HistoryVariantOf<WallLaw>::type wall_history;
  // --- walls --------------------------------------------------------------------------------
  std::array<double, kWallCount> wall_position{};
  std::array<double, kWallCount> wall_reference_position{};  // at the last rebuild
  std::array<WallControl, kWallCount> wall_control{};
  // Force of the particles on each wall (Eigen vectors are not zeroed by {}: spelled out).
  std::array<Vec3, kWallCount> wall_force{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                          Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<double, kWallCount> wall_stiffness{};  // Σ (k_n + γ_n/Δt) of its contacts
  std::array<int, kWallCount> wall_contacts{};
  Box strain_reference;  // wall positions at which strains are zero
  // --- bond failures (eq 9) of the run, in the engine's fixed chunk order -------------------
  CrackLog cracks;
  // --- time ---------------------------------------------------------------------------------
  double time = 0.0;
  double dt = 0.0;
  double first_auto_dt = 0.0;
  std::int64_t step = 0;
  std::int64_t rebuilds = 0;
  bool rebuild_needed = true;
  bool masses_scaled = false;  // density scaling has changed mass / inverse_inertia
  Controls controls;
  EnergyBudget energy;
  std::vector<GroupState> groups;
};

// A numerical failure of the run.
class SimulationFailure : public std::runtime_error {
 public:
  enum class Kind { non_finite, escaped, timestep_collapse };
  SimulationFailure(Kind kind, std::int64_t step, double time, std::int32_t particle_id,
                    std::int32_t other_id, const std::string& what)
      : std::runtime_error(what),
        kind(kind),
        step(step),
        time(time),
        particle_id(particle_id),
        other_id(other_id) {}
  Kind kind;
  std::int64_t step;
  double time;
  std::int32_t particle_id;  // offending particle (−1: none)
  std::int32_t other_id;  // its partner in the offending contact: a particle id, −1 − wall, or
                          // kNoPartner
  static constexpr std::int32_t kNoPartner = -100;
};

// A snapshot file or buffer that is corrupt, of another format version, or of another model
// (the error of common/byte_stream.hpp's reader, which every saved state is read with).
using SnapshotError = common::CorruptData;

// An in-memory snapshot: the same bytes as a snapshot file.
struct Snapshot {
  std::vector<unsigned char> bytes;
};

// The spheres and plates of a snapshot, read without its model (grainwave export): by particle
// id. `mass` is the integrator's, scaled where masses_scaled (density scaling) says so.
struct SnapshotSpheres {
  std::vector<Vec3> position, velocity, spin;  // m, m/s, rad/s
  std::vector<double> radius, mass;            // m, kg
  Box box;                                     // the six plates' positions
  double time = 0.0;
  std::int64_t step = 0;
  bool masses_scaled = false;
};
// Throws SnapshotError for a file that is not a readable snapshot of this build's format.
SnapshotSpheres read_snapshot_spheres(const Snapshot& snapshot);
SnapshotSpheres read_snapshot_spheres(const std::filesystem::path& file);
// A snapshot of `payload` with a valid header and checksum, and the payload of one (tests and
// fuzzing: an edited state re-sealed, as a careless or hostile edit would leave it).
Snapshot seal_snapshot(const std::vector<unsigned char>& payload, std::uint64_t model_hash);
std::vector<unsigned char> snapshot_payload(const Snapshot& snapshot);  // SnapshotError if bad

// One contact as seen from outside (ids, not indices).
struct ContactInfo {
  std::int32_t id_i;  // particle
  std::int32_t id_j;  // particle, or −1 − wall for a wall contact
  Vec3 normal;        // from i towards j
  Vec3 point;         // contact point (middle of the overlap)
  double overlap;
  double normal_force;  // compression > 0
  Vec3 force_on_j;      // total (normal + shear)
  Vec3 shear_force;     // tangential part of force_on_j
};

struct Coordination {
  double mean = 0.0;        // 2 C / N, all particles, pair contacts only
  double mechanical = 0.0;  // mean number of load-bearing contacts (pairs + walls) of
                            // non-rattlers
  int rattlers = 0;         // particles with fewer than min_contacts load-bearing contacts
  int contacts = 0;         // load-bearing pair contacts C
  int wall_contacts = 0;
};

struct ParticleStepArrays;  // dem/simd/batch_kernels.hpp

class Simulation {
 public:
  // positions by particle id. Throws std::invalid_argument for a bad model or position.
  Simulation(Model model, const std::vector<Vec3>& positions);

  const Model& model() const { return model_; }
  // The pair law has plastic increments that Controls::freeze_plasticity switches off.
  bool plasticity_can_freeze() const;
  const State& state() const { return state_; }
  std::size_t size() const { return model_.size(); }

  // OpenMP threads for this simulation (0: OpenMP default). Results do not depend on it.
  // The steps use at most this many: fewer while measured steps show a smaller team to be faster
  // (another process busy on a core, dem/engine/team_governor.hpp), unless
  // set_adaptive_team(false).
  void set_threads(int threads) { threads_ = threads; }
  int threads() const { return threads_; }
  void set_adaptive_team(bool on) { team_governor_.set_adaptive(on); }
  const TeamGovernor& team_governor() const { return team_governor_; }
  // The instruction set of the passes (dem/engine/kernel_choice.hpp): Hertz–Mindlin and Li–Fjær
  // pairs and Hertz–Mindlin walls through the lane passes of AVX2 or AVX-512, the particles'
  // gather and leapfrog through an AVX-512 kernel (dem/simd/batch_kernels.hpp), all bit for bit
  // the scalar code's results; the scalar pass otherwise. Each is bitwise the same for any thread
  // count. The default comes from the
  // environment (GRAINWAVE_PAIR_KERNELS). Throws std::invalid_argument for a kit this CPU does not
  // run.
  void set_kernel_isa(KernelIsa isa);
  KernelIsa kernel_isa() const { return kernel_isa_; }
  // On: the widest kit this CPU runs; off: the scalar pass.
  void set_vector_kernels(bool on) { kernel_isa_ = on ? best_kernel_isa() : KernelIsa::scalar; }
  bool vector_kernels() const { return kernel_isa_ != KernelIsa::scalar; }
  // The pair contacts run through a vector pass: a vector kit, and a pair law with a lane pass
  // (Hertz–Mindlin, Li–Fjær).
  bool pair_kernel_vectorized() const;
  // The wall contacts do: a vector kit and a Hertz–Mindlin wall law.
  bool wall_kernel_vectorized() const;

  // Advance. Throws SimulationFailure.
  void step();
  void run(std::int64_t steps);

  Controls& controls() { return state_.controls; }
  const Controls& controls() const { return state_.controls; }
  double time() const { return state_.time; }
  std::int64_t step_count() const { return state_.step; }
  // The Δt of the next step (estimated now if automatic and not yet known).
  double timestep();

  // --- particles by id ----------------------------------------------------------------------
  Vec3 position(int id) const { return state_.position[state_.index_of[id]]; }
  Vec3 velocity(int id) const { return state_.velocity[state_.index_of[id]]; }
  Vec3 spin(int id) const { return state_.spin[state_.index_of[id]]; }
  Vec3 force(int id) const { return state_.force[state_.index_of[id]]; }
  Vec3 torque(int id) const { return state_.torque[state_.index_of[id]]; }
  double mass(int id) const { return state_.mass[state_.index_of[id]]; }
  void set_velocity(int id, const Vec3& v) { state_.velocity[state_.index_of[id]] = v; }
  void set_spin(int id, const Vec3& w) { state_.spin[state_.index_of[id]] = w; }
  // Moves a particle (invalidates the neighbour list: the next step rebuilds).
  void set_position(int id, const Vec3& x);

  // --- groups (probes) ----------------------------------------------------------------------
  // A named set of particles; returns its handle.
  int define_group(std::vector<std::int32_t> ids);
  // From the next step on, every particle of the group moves with velocity v (forces on it are
  // ignored for its translation; its spin evolves normally) until release_group().
  void prescribe_velocity(int group, const Vec3& v);
  void release_group(int group);
  // Mean of v_{n+½} over the group.
  Vec3 mean_velocity(int group) const;

  // --- walls --------------------------------------------------------------------------------
  double wall_position(Wall w) const { return state_.wall_position[static_cast<int>(w)]; }
  void set_wall_velocity(Wall w, double velocity);  // along +axis
  void set_wall_servo(Wall w, double target_stress, double relaxation = 0.5,
                      double max_velocity = 1.0);
  const WallControl& wall_control(Wall w) const { return state_.wall_control[static_cast<int>(w)]; }
  // Stress on the wall = normal force / current area (Pa, compression > 0).
  double wall_stress(Wall w) const;
  // Strain of axis a from plate positions, (L0 − L)/L0 (compression > 0).
  Vec3 wall_strain() const;
  // Mean of the two walls of each axis.
  Vec3 wall_stresses() const;
  // Makes the current plate positions the zero of wall_strain().
  void reset_strain_reference();
  Box wall_box() const;

  // --- bonding (specimen genesis) ----------------------------------------------------------
  // Calls Law::bond() on every particle pair with centre gap |x_j − x_i| − r_i − r_j ≤
  // gap_tolerance (m) and marks it in contact; returns how many. Needs a law with a bond() hook
  // (std::logic_error otherwise) and gap_tolerance < skin.
  int bond_touching_pairs(double gap_tolerance);

  // --- measurements (after a step: forces of x_n, positions x_{n+1}) -----------------------
  // Love–Weber stress −(1/V) Σ_p Σ_c (x_c − x_p) ⊗ f_c over the given particle ids (all if
  // empty) and volume V (the wall box if <= 0). Compression positive.
  Eigen::Matrix3d love_weber_stress(const std::vector<std::int32_t>& ids = {},
                                    double volume = 0.0) const;
  Coordination coordination(int min_contacts = 2) const;
  const EnergyBudget& energy() const { return state_.energy; }
  // Kinetic energy of v_{n+½} (does not need track_energy).
  double kinetic_energy() const;
  // mean_p |Σ F_p| / mean_c |F_c| (0 without contacts).
  double unbalanced_force_ratio() const;
  std::vector<ContactInfo> contacts() const;
  int contact_count() const;
  // Every bond failure so far (eq 9), with time, step, mode, position, pair and stresses; counts
  // by mode are CrackLog::counts(). Part of the state: snapshots carry it.
  const CrackLog& crack_log() const { return state_.cracks; }
  double contacts_per_particle() const { return 2.0 * contact_count() / double(size()); }
  // Re-evaluates contact forces at the current positions without advancing time or moving
  // anything (histories advance as at the start of a step). For tests and measurements.
  void evaluate_forces();

  // --- reproducibility ----------------------------------------------------------------------
  // Hash of the full State (positions, velocities, spins, contacts and histories, walls, time,
  // controls, energy). Equal hashes: bitwise-equal continuations.
  std::uint64_t state_hash() const;
  Snapshot snapshot() const;
  void restore(const Snapshot& snapshot);  // throws SnapshotError
  void save_snapshot(const std::filesystem::path& file) const;
  void load_snapshot(const std::filesystem::path& file);  // throws SnapshotError

  // --- output -------------------------------------------------------------------------------
  // VTU of the particles and of the contact network, a line per contact between the centres:
  // fields, units and bond states in dem/engine/vtu_output.hpp; ParaView and meshio read both.
  void write_particles_vtu(const std::filesystem::path& file) const;
  void write_contacts_vtu(const std::filesystem::path& file) const;

  // Neighbour rebuild now (normally automatic).
  void rebuild_neighbours();
  // Memory held by the State (bytes), for the benchmark's per-particle figure.
  std::size_t state_bytes() const;

 private:
  template <class PL, class WL>
  friend struct Kernels;
  friend struct PassSupport;
  void serialize(std::vector<unsigned char>& out) const;
  void deserialize(const unsigned char* data, std::size_t size);
  void estimate_timestep_now();
  void apply_true_masses();
  // The step (dem/engine/simulation_step.cpp): do_step runs these phases in this order.
  struct StepPlan;
  void do_step(bool integrate);
  StepPlan plan_step(bool integrate);
  ParticleStepArrays particle_step_arrays(const StepPlan& plan);
  void run_force_and_motion(const StepPlan& plan);
  void contact_pass(const StepPlan& plan);
  void size_particles_for_step(const StepPlan& plan);
  double critical_step_of(int i, const StepPlan& plan);
  void integrate_thread_block(const StepPlan& plan, const ParticleStepArrays& arrays);
  ChunkMotion sum_chunk_motion(int n) const;
  void record_pass_cracks();
  void sum_wall_loads();
  void drive_servos();
  double next_timestep(const StepPlan& plan, int& stiffest);
  double move_walls(const StepPlan& plan);
  void book_energy(int chunks);
  void advance_clock(double next_dt, double max_disp2, double max_wall);
  [[noreturn]] void throw_non_finite(int bad, std::int64_t step, double time) const;
  [[noreturn]] void throw_escaped(int escaped, std::int64_t step, double time) const;
  [[noreturn]] void throw_timestep_collapse(int stiffest, double next_dt, std::int64_t step,
                                            double time) const;
  // The vector kernels are switched on and this CPU runs them (each kernel adds its own terms).
  bool particle_kernel_vectorized() const;  // the AVX-512 gather and leapfrog
  // pair_owner_, wall_owner_, incoming_position_ from State::pair_start, wall_start and
  // incoming_slot
  void index_slot_owners();

  Model model_;
  State state_;
  int threads_ = 0;
  KernelIsa kernel_isa_ = KernelIsa::scalar;
  // Scratch of the step (not state: rewritten every step).
  // Force and torque on j of each pair slot, 6 doubles at the slot's place in the incoming lists
  // (incoming_position_), so that the gather reads each particle's in one run.
  std::vector<double> pair_load_j_;
  std::vector<std::int32_t> incoming_position_;  // of each pair slot in State::incoming_slot
  Vec3 pair_force_on_j(std::size_t k) const {
    return Vec3::Map(pair_load_j_.data() + 6 * static_cast<std::size_t>(incoming_position_[k]));
  }
  Vec3 pair_torque_on_j(std::size_t k) const {
    return Vec3::Map(pair_load_j_.data() + 6 * static_cast<std::size_t>(incoming_position_[k]) + 3);
  }
  std::vector<std::int32_t> pair_owner_;  // particle i of each pair slot (the vector passes)
  std::vector<std::int32_t> wall_owner_;  // particle of each wall slot (the vector passes)
  std::vector<Vec3> wall_force_on_wall_;
  std::vector<double> wall_kn_;
  std::vector<double> pair_kn_, pair_kt_, pair_kb_, wall_kt_;
  std::vector<ChunkSums> chunk_sums_;
  // Bond failures of one contact pass, per particle chunk; merged in chunk order into
  // State::cracks, so the log does not depend on the thread count.
  std::vector<std::vector<Crack>> chunk_cracks_;
  std::vector<ChunkMotion> chunk_motion_;
  // The threads' blocks of chunks, thread t taking [thread_split_[t], thread_split_[t + 1]); the
  // contact pass and the integration split so, so a thread integrates the particles whose
  // contacts it computed. Moved a chunk at a time towards equal busy times (contact pass and
  // integration, balance_threads): where the split falls never changes a result, only who
  // computes what.
  std::vector<int> thread_split_;
  std::vector<int> parked_split_;            // the split of the team used before the current one
  std::vector<double> thread_busy_seconds_;  // this step's, per thread
  std::vector<double> thread_load_;          // smoothed busy seconds per thread
  int balance_hold_ = 0;                     // steps to wait after a move
  std::pair<int, int> thread_block() const;
  // thread_split_ for a team of `threads` over `chunks` chunks: kept, the parked one, or even.
  void use_thread_split(int threads, int chunks);
  void balance_threads();
  TeamGovernor team_governor_;
  std::vector<Vec3> group_velocity_;
  std::vector<double> particle_critical_dt_;
  bool want_stiffness_ = false;
};

}  // namespace grainwave::dem
