#pragma once
// Laboratory stress paths on the six-plate cell (Li & Fjær 2012 §3; docs/theory.md §6.4).
//
// A path is a list of segments. In a segment every axis is either
//   stress-controlled: both plates servo-held at a target stress, which ramps from the previous
//                      target at a set rate (Pa/s) or jumps (rate 0); or
//   strain-controlled: both plates move symmetrically at a set strain rate (1/s, compression
//                      positive; 0 = plates fixed, as the lateral plates of uniaxial compaction).
//   hold:              both plates still (strain rate 0): relaxation at fixed platens.
// A segment ends when its first stop criterion is met: on the driving axis a strain, a stress or
// a strain past the peak of the differential stress; on any segment a time or a number of steps
// since its start, or quiet (unbalanced-force ratio, or kinetic over elastic energy, below a
// bound); an all-stress segment without any of them ends when every target is reached and held
// (stress within `settle_tolerance`, unbalanced-force ratio below `settle_unbalanced_ratio`).
// Unload–reload cycles can be inserted on the driving axis of a strain-controlled segment at
// chosen strains or stresses. Stress targets ramp from the stresses the plates carry when the
// path starts (and, for an axis that was strain-controlled, when the segment starts).
//
// The path samples the plate stresses and strains every `sample_interval` steps (the record the
// static moduli are fitted on) and raises a stage every Δε or Δσ, calling a callback with the
// simulation, so that measurements and dynamic probes attach to stages.
//
// A path can be saved after any stage and continued later (save_state / restore_state /
// resume, with a snapshot of the simulation taken at the same moment): the continuation is
// bitwise that of the uninterrupted run (verification/case_runner.hpp writes such checkpoints).
//
// Strains of stop criteria and cycles (until_strain, past_peak_strain, Cycle::at_strain) count
// from the start of their segment, so a triaxial segment's 1.5 % is the axial strain of the
// deviatoric loading. Recorded strains are from the plate positions relative to the strain
// reference of the simulation (the path resets it at its start: strains are zero at the start of
// the path); stresses from the plates. Compression positive. SI units. With a gauge margin set,
// each sample also keeps the interior strain of a StrainGauge (lab/strain_gauge.hpp) taken at the
// start of the path: the strain of the material away from the plates, which the stop criteria do
// not use (they stay on the plates, as a laboratory's displacement control).
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "dem/engine/simulation.hpp"
#include "lab/strain_gauge.hpp"

namespace grainwave::lab {

inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

enum class AxisMode : std::uint8_t { stress, strain_rate };

struct AxisProgram {
  AxisMode mode = AxisMode::stress;
  double stress = 0.0;       // stress mode: final target (Pa)
  double stress_rate = 0.0;  // stress mode: ramp rate of the target (Pa/s, > 0); 0: a jump
  double strain_rate = 0.0;  // strain mode: dε/dt (1/s); compression > 0; 0 = fixed plates
  static AxisProgram hold_stress(double stress, double rate = 0.0) {
    return {AxisMode::stress, stress, rate, 0.0};
  }
  static AxisProgram strain(double rate) { return {AxisMode::strain_rate, 0.0, 0.0, rate}; }
  static AxisProgram hold() { return strain(0.0); }
};

// An unload–reload cycle on the driving axis: at the first loading sample where the axis strain
// reaches at_strain (or its stress reaches at_stress) the plates reverse until the axis stress
// has fallen by unload_by, then reload at the loading rate until the reversal strain is regained.
struct Cycle {
  double at_strain = kUnset;
  double at_stress = kUnset;
  double unload_by = 0.0;  // Pa, > 0
};

struct Segment {
  std::string name;
  std::array<AxisProgram, 3> axes{};
  int drive_axis = 2;                // the axis of stop criteria, peak and cycles
  double until_strain = kUnset;      // stop at this drive-axis strain
  double until_stress = kUnset;      // stop at this drive-axis stress
  double past_peak_strain = kUnset;  // stop this far (strain) past the peak differential stress
  double until_time = kUnset;        // stop this long (s) after the segment's start
  std::int64_t until_steps = 0;      // stop this many steps after its start (0: not set)
  // Quiet: stop once the unbalanced-force ratio, or the kinetic over the elastic energy (the
  // path tracks energy during such a segment), is below the bound.
  double quiet_force_ratio = kUnset;
  double quiet_energy_ratio = kUnset;
  std::vector<Cycle> cycles;
  std::int64_t max_steps = 50'000'000;  // a segment that does not end is a failure
};

// Stages: every `every` of the stage coordinate — a strain (drive-axis strain, or ε_v in an
// all-stress segment) or a stress (drive-axis stress, or σ_m in an all-stress segment).
struct StageRule {
  enum class Measure : std::uint8_t { strain, stress } measure = Measure::strain;
  double every = 1e-3;
  bool at_start = false;  // also a stage at the path's start, before anything moves
};

// The segment names a stop criterion of its own (else an all-stress segment ends settled).
bool has_own_stop(const Segment& s);

struct PathControls {
  int sample_interval = 20;          // steps between record samples
  double servo_relaxation = 0.5;     // α_s of docs/theory.md §6.4
  double servo_max_velocity = 0.05;  // m/s (a hydrostatic ramp of 1 GPa/s needs ~0.01)
  double settle_tolerance = 0.005;   // all-stress segments: |σ − target| / target
  double settle_unbalanced_ratio = 1e-2;
  double servo_error_floor = 1e5;  // Pa: relative servo errors use max(|target|, this)
  // A settling segment whose targets are reached but which has not come 1 % closer to settled
  // (servo error over settle_tolerance, unbalanced-force ratio over its bound, the larger) for
  // this many steps has stalled (e.g. plates capped at a negligible speed): a failure naming the
  // segment and both quantities, not a run to max_steps.
  std::int64_t stall_steps = 500'000;
  // Interior strain gauge: particles at least this far inside every plate at the start of the
  // path (m); unset: no gauge (Sample::gauge_strain NaN).
  double gauge_margin = kUnset;
};

enum class Branch : std::uint8_t { loading = 0, unloading = 1, reloading = 2 };

struct Sample {
  double time = 0.0;
  std::int64_t step = 0;
  dem::Vec3 stress = dem::Vec3::Zero();  // plates, per axis (Pa)
  dem::Vec3 strain = dem::Vec3::Zero();  // plates
  dem::Vec3 gauge_strain =
      dem::Vec3::Constant(kUnset);       // interior gauge, normal components (NaN: none)
  dem::Vec3 target = dem::Vec3::Zero();  // servo targets (NaN for strain-controlled axes)
  int segment = 0;
  Branch branch = Branch::loading;
  double mean_stress() const { return stress.mean(); }
  double volumetric_strain() const { return strain.sum(); }
};

// A reversal of an unload–reload cycle: record indices where unloading and reloading started
// and where the reload regained the reversal strain (or the path ended).
struct Reversal {
  int segment = 0;
  std::size_t unload_start = 0, reload_start = 0, reload_end = 0;
};

struct SegmentSummary {
  std::string name;
  std::size_t first_sample = 0, last_sample = 0;  // [first, last] in the record
  double peak_differential_stress = kUnset;       // drive σ − mean of the other two (Pa)
  std::size_t peak_sample = 0;
  double max_strain_rate = 0.0;  // largest |dε_a/dt| between samples (1/s)
  double max_servo_error = 0.0;  // over the segment, relative (see PathControls)
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
};

struct StageEvent {
  int stage = 0;
  int segment = 0;
  const Segment* segment_spec = nullptr;
  std::size_t sample = 0;    // record index of the stage
  double servo_error = 0.0;  // max relative servo error since the previous stage
  bool segment_end = false;
};

class StressPath {
 public:
  using StageCallback = std::function<void(dem::Simulation&, const StageEvent&)>;
  // Called after each stage once the path's own bookkeeping of it is done (at a segment's last
  // stage: once the segment is closed): the moment that save_state() and a snapshot of the
  // simulation capture for resume().
  using ResumePointCallback = std::function<void(dem::Simulation&)>;

  StressPath(std::vector<Segment> segments, StageRule stages, PathControls controls = {});

  // Runs every segment; calls on_stage at each stage (and at the end of each segment), then
  // after_stage. Throws std::runtime_error for a segment that does not end within its max_steps,
  // and lets SimulationFailure (and whatever the callbacks throw) through.
  void run(dem::Simulation& sim, const StageCallback& on_stage = {},
           const ResumePointCallback& after_stage = {});
  // Continues from the state of restore_state(), on a simulation restored from the snapshot
  // taken at the same resume point: the stages after it, as run() would have reached them.
  // std::logic_error if no state was restored.
  void resume(dem::Simulation& sim, const StageCallback& on_stage = {},
              const ResumePointCallback& after_stage = {});

  // The path's state at the last resume point (during after_stage: that stage's), as bytes:
  // record, reversals, closed segments' summaries and everything the running segment keeps
  // (servo targets, branch and cycle, peak, stage coordinate, stage number).
  std::vector<unsigned char> save_state() const;
  // Throws SnapshotError for truncated or corrupt data or the state of a path with another
  // number of segments; the path is then unchanged.
  void restore_state(const std::vector<unsigned char>& bytes);
  // The number of the next stage: 0 before run(), the stage after the last completed one.
  int next_stage() const { return progress_.stage; }

  const std::vector<Sample>& record() const { return record_; }
  const std::vector<Reversal>& reversals() const { return reversals_; }
  const std::vector<SegmentSummary>& summaries() const { return summaries_; }
  const std::vector<Segment>& segments() const { return segments_; }
  // The interior gauge (empty without a gauge margin, or before run()).
  const StrainGauge& gauge() const { return gauge_; }

 private:
  // Everything the path keeps from one stage to the next besides the record, the reversals and
  // the closed segments' summaries.
  struct Progress {
    int segment = 0;                       // the segment running, or the next to start
    bool in_segment = false;               // false: `segment` has not started
    int stage = 0;                         // the next stage's number
    dem::Vec3 length = dem::Vec3::Zero();  // plate distances at the start of the path
    dem::Vec3 target = dem::Vec3::Zero();  // servo targets; carry over from segment to segment
    // The running segment.
    SegmentSummary summary;
    std::int64_t start_step = 0;
    double strain_origin = 0.0;  // drive-axis strain at its start
    double last_stage_coordinate = 0.0;
    double servo_error_since_stage = 0.0;
    Branch branch = Branch::loading;
    std::size_t next_cycle = 0;
    double reversal_strain = 0.0, reversal_stress = 0.0;
    Reversal reversal;
    double peak = -std::numeric_limits<double>::infinity();  // differential stress, loading
    double peak_strain = 0.0;
    bool restore_energy_off = false;  // tracking switched on for a quiet-by-energy stop
    // Stall detection of a settling segment: its closest approach to settled, and when.
    double stall_best = std::numeric_limits<double>::infinity();
    std::int64_t stall_since = 0;
  };

  void sample(dem::Simulation& sim, int segment, Branch branch, const dem::Vec3& target);
  void advance(dem::Simulation& sim, const StageCallback& on_stage,
               const ResumePointCallback& after_stage);
  void begin_segment(dem::Simulation& sim);
  void end_segment(dem::Simulation& sim);
  void apply_controls(dem::Simulation& sim) const;
  double stage_coordinate(const Sample& s) const;
  // The present unbalanced-force ratio, evaluated on first use in a sample.
  using UnbalancedRatio = std::function<double()>;
  bool stop_reached(const dem::Simulation& sim, const Segment& seg, bool settled,
                    const UnbalancedRatio& unbalanced) const;
  void check_stall(const dem::Simulation& sim, const Segment& seg, double servo_error,
                   const UnbalancedRatio& unbalanced);
  void check_cycle_reachable(const Segment& seg) const;
  void raise_start_stage(dem::Simulation& sim, const StageCallback& on_stage,
                         const ResumePointCallback& after_stage);

  std::vector<Segment> segments_;
  StageRule stages_;
  PathControls controls_;
  std::vector<Sample> record_;
  std::vector<Reversal> reversals_;
  std::vector<SegmentSummary> summaries_;
  Progress progress_;
  StrainGauge gauge_;
  bool resumable_ = false;  // restore_state() was called
};

// The paper's programmes (stress rate Pa/s, strain rate 1/s, compression positive).
Segment hydrostatic_segment(double stress, double stress_rate);
// Hydrostatic to σ_h, then axial strain rate with lateral plates servo-held at σ_h.
std::vector<Segment> triaxial_path(double confining_stress, double stress_rate, double strain_rate,
                                   double until_strain, double past_peak_strain = kUnset);
// Hydrostatic to σ_0, then lateral plates fixed and axial strain increased.
std::vector<Segment> uniaxial_strain_path(double initial_stress, double stress_rate,
                                          double strain_rate, double until_strain);

// Bonds of a Li–Fjær simulation by state (0 for other laws): every bond failure (eq 9) turns a
// bonded contact into a broken one or deletes it, and no bond forms after genesis, so
// initial − bonded is the number of cracks.
struct BondCounts {
  int bonded = 0;
  int broken_in_contact = 0;  // broken contacts still touching
  int unbonded_in_contact = 0;
};
BondCounts count_bonds(const dem::Simulation& sim);

// 2 C / N with C the pair contacts in the contact list: touching pairs and every bond (a bond
// under no load is a contact too, unlike Simulation::coordination(), which counts load-bearing
// contacts only). The paper's coordination number (§5.1: it rises slightly under hydrostatic
// loading).
double contact_coordination(const dem::Simulation& sim);

// Eq (16): ε_c,pz = (1/n) Σ_contacts u_n,p/(r_1 + r_2) · P over the n pair contacts in the
// contact list, P = |Δz|/Δl (printed form) or (Δz/Δl)² (squared = true); Δl the centre distance,
// Δz its z component. 0 for laws without a plastic overlap or without contacts.
double plastic_deformation_indicator(const dem::Simulation& sim, bool squared = false);

// Inertial number I = ε̇ d̄ sqrt(ρ / P) (docs/theory.md §6.5): ρ the (possibly scaled) density of
// the elements, P the mean stress; quasi-static when ≪ 1e-3.
double inertial_number(double strain_rate, double mean_diameter, double density,
                       double mean_stress);

}  // namespace grainwave::lab
