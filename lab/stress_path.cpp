#include "lab/stress_path.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dem/engine/byte_stream_vec3.hpp"

namespace grainwave::lab {

using dem::Box;
using dem::HistoryArray;
using dem::LiFjaerLaw;
using dem::Simulation;
using dem::SnapshotError;
using dem::State;
using dem::Vec3;
using dem::Wall;

namespace {

bool is_set(double v) {
  return !std::isnan(v);
}

bool all_stress(const Segment& s) {
  return std::all_of(s.axes.begin(), s.axes.end(),
                     [](const AxisProgram& a) { return a.mode == AxisMode::stress; });
}

void validate(const Segment& s) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("stress path segment '" + s.name + "': " + what);
  };
  if (s.drive_axis < 0 || s.drive_axis > 2) fail("drive_axis must be 0, 1 or 2");
  for (const AxisProgram& a : s.axes) {
    if (a.mode == AxisMode::stress && !(a.stress_rate >= 0.0)) fail("stress_rate must be >= 0");
    if (!std::isfinite(a.stress) || !std::isfinite(a.strain_rate)) fail("non-finite program");
  }
  if (!all_stress(s) && !has_own_stop(s))
    fail(
        "a strain-controlled or hold segment needs a stop: until_strain, until_stress, "
        "past_peak_strain, until_time, until_steps or until_quiet");
  if (is_set(s.until_time) && !(s.until_time > 0.0)) fail("until_time must be > 0");
  if (s.until_steps < 0) fail("until_steps must be > 0");
  for (double bound : {s.quiet_force_ratio, s.quiet_energy_ratio})
    if (is_set(bound) && !(bound > 0.0)) fail("an until_quiet bound must be > 0");
  if (!s.cycles.empty() && s.axes[s.drive_axis].mode != AxisMode::strain_rate)
    fail("unload-reload cycles need a strain-controlled driving axis");
  for (const Cycle& c : s.cycles) {
    if (is_set(c.at_strain) == is_set(c.at_stress)) fail("a cycle needs at_strain or at_stress");
    if (!(c.unload_by > 0.0)) fail("a cycle needs unload_by > 0");
  }
  if (s.max_steps <= 0) fail("max_steps must be > 0");
}

double differential(const Vec3& stress, int axis) {
  return stress[axis] - 0.5 * (stress[(axis + 1) % 3] + stress[(axis + 2) % 3]);
}

}  // namespace

bool has_own_stop(const Segment& s) {
  return is_set(s.until_strain) || is_set(s.until_stress) || is_set(s.past_peak_strain) ||
         is_set(s.until_time) || s.until_steps > 0 || is_set(s.quiet_force_ratio) ||
         is_set(s.quiet_energy_ratio);
}

StressPath::StressPath(std::vector<Segment> segments, StageRule stages, PathControls controls)
    : segments_(std::move(segments)), stages_(stages), controls_(controls) {
  if (segments_.empty()) throw std::invalid_argument("stress path: no segments");
  for (const Segment& s : segments_) validate(s);
  if (!(stages_.every > 0.0))
    throw std::invalid_argument("stress path: stage interval must be > 0");
  if (controls_.sample_interval < 1)
    throw std::invalid_argument("stress path: sample_interval must be >= 1");
}

void StressPath::sample(Simulation& sim, int segment, Branch branch, const Vec3& target) {
  Sample s;
  s.time = sim.time();
  s.step = sim.step_count();
  s.stress = sim.wall_stresses();
  s.strain = sim.wall_strain();
  if (!gauge_.empty()) s.gauge_strain = gauge_.normal_strain(sim);
  s.target = target;
  s.segment = segment;
  s.branch = branch;
  record_.push_back(s);
}

void StressPath::run(Simulation& sim, const StageCallback& on_stage,
                     const ResumePointCallback& after_stage) {
  record_.clear();
  reversals_.clear();
  summaries_.clear();
  progress_ = Progress{};
  sim.reset_strain_reference();
  gauge_ =
      is_set(controls_.gauge_margin) ? StrainGauge(sim, controls_.gauge_margin) : StrainGauge{};
  const Box reference = sim.wall_box();
  progress_.length = reference.hi - reference.lo;
  // Servo targets carry over from segment to segment; they start at the present plate stresses.
  progress_.target = sim.wall_stresses();
  sample(sim, 0, Branch::loading, progress_.target);
  if (stages_.at_start) raise_start_stage(sim, on_stage, after_stage);
  advance(sim, on_stage, after_stage);
}

void StressPath::raise_start_stage(Simulation& sim, const StageCallback& on_stage,
                                   const ResumePointCallback& after_stage) {
  if (on_stage) {
    StageEvent ev;
    ev.stage = progress_.stage;
    ev.segment = 0;
    ev.segment_spec = &segments_[0];
    ev.sample = 0;
    on_stage(sim, ev);
  }
  ++progress_.stage;
  if (after_stage) after_stage(sim);
}

void StressPath::resume(Simulation& sim, const StageCallback& on_stage,
                        const ResumePointCallback& after_stage) {
  if (!resumable_) throw std::logic_error("StressPath::resume: no state was restored");
  if (gauge_.last_id() >= static_cast<int>(sim.size()))
    throw SnapshotError("stress path state with a strain gauge of another specimen");
  // The wall controls are the simulation's (restored with it): nothing is set again here.
  advance(sim, on_stage, after_stage);
}

double StressPath::stage_coordinate(const Sample& s) const {
  // Drive-axis strain / stress, or ε_v / σ_m in an all-stress segment.
  const Segment& seg = segments_[progress_.segment];
  const bool stress_only = all_stress(seg);
  if (stages_.measure == StageRule::Measure::strain)
    return stress_only ? s.volumetric_strain() : s.strain[seg.drive_axis];
  return stress_only ? s.mean_stress() : s.stress[seg.drive_axis];
}

void StressPath::apply_controls(Simulation& sim) const {
  const Progress& p = progress_;
  const Segment& seg = segments_[p.segment];
  for (int a = 0; a < 3; ++a) {
    const AxisProgram& program = seg.axes[a];
    const Wall lo = static_cast<Wall>(2 * a), hi = static_cast<Wall>(2 * a + 1);
    if (program.mode == AxisMode::stress) {
      sim.set_wall_servo(lo, p.target[a], controls_.servo_relaxation, controls_.servo_max_velocity);
      sim.set_wall_servo(hi, p.target[a], controls_.servo_relaxation, controls_.servo_max_velocity);
    } else {
      double rate = program.strain_rate;
      if (a == seg.drive_axis && p.branch == Branch::unloading) rate = -rate;
      // ε = (L0 − L)/L0: each plate moves inwards at ε̇ L0 / 2.
      const double v = 0.5 * rate * p.length[a];
      sim.set_wall_velocity(lo, v);
      sim.set_wall_velocity(hi, -v);
    }
  }
}

namespace {

// Refuses, before it runs, a segment whose own rates need more steps than its budget at the
// present Δt (it would otherwise run for hours to the same max_steps failure): each stress ramp
// takes |Δσ| / (stress_rate Δt) steps, the drive axis |until_strain| / (strain_rate Δt).
void refuse_beyond_budget(const Segment& seg, const Vec3& target, double dt) {
  constexpr const char* kAxes = "xyz";
  double steps = 0.0;
  std::ostringstream why;
  auto consider = [&](double n, int axis, const char* key, double rate, const char* unit,
                      const char* over, double amount) {
    if (!(n > steps)) return;
    steps = n;
    why.str("");
    why << kAxes[axis] << ": " << key << " " << rate << " " << unit << " " << over << " " << amount;
  };
  for (int a = 0; a < 3; ++a) {
    const AxisProgram& program = seg.axes[a];
    const double span = std::abs(program.stress - target[a]);
    if (program.mode == AxisMode::stress && program.stress_rate > 0.0)
      consider(span / (program.stress_rate * dt), a, "stress_rate", program.stress_rate, "Pa/s",
               "over Pa", span);
  }
  const int d = seg.drive_axis;
  const AxisProgram& drive = seg.axes[d];
  if (drive.mode == AxisMode::strain_rate && drive.strain_rate != 0.0 && is_set(seg.until_strain))
    consider(std::abs(seg.until_strain) / (std::abs(drive.strain_rate) * dt), d, "strain_rate",
             drive.strain_rate, "/s", "to until_strain", seg.until_strain);
  if (seg.until_steps > 0)
    consider(static_cast<double>(seg.until_steps), d, "until_steps", 0.0, "", "steps",
             static_cast<double>(seg.until_steps));
  if (is_set(seg.until_time))
    consider(seg.until_time / dt, d, "until_time", seg.until_time, "s", "at dt", dt);
  if (steps > static_cast<double>(seg.max_steps)) {
    std::ostringstream os;
    os << "stress path segment '" << seg.name << "' needs about " << steps
       << " steps at Δt = " << dt << " s (" << why.str() << "), beyond its budget of "
       << seg.max_steps
       << " steps; raise the rate, or the budget (numerics.max_steps_per_segment, "
          "grainwave run --max-steps)";
    throw std::runtime_error(os.str());
  }
}

}  // namespace

void StressPath::begin_segment(Simulation& sim) {
  Progress& p = progress_;
  const Segment& seg = segments_[p.segment];
  refuse_beyond_budget(seg, p.target, sim.timestep());
  p.in_segment = true;
  p.summary = SegmentSummary{};
  p.summary.name = seg.name;
  p.summary.first_sample = record_.size() - 1;
  p.start_step = sim.step_count();
  // Strains of the stop criteria and cycles count from the start of the segment.
  p.strain_origin = record_.back().strain[seg.drive_axis];
  p.last_stage_coordinate = stage_coordinate(record_.back());
  p.servo_error_since_stage = 0.0;
  p.branch = Branch::loading;
  p.next_cycle = 0;
  p.reversal_strain = p.reversal_stress = 0.0;
  p.reversal = Reversal{};
  p.peak = -std::numeric_limits<double>::infinity();
  p.peak_strain = 0.0;
  // Kinetic over elastic energy needs the energy budget; results do not depend on it.
  p.stall_best = std::numeric_limits<double>::infinity();
  p.stall_since = sim.step_count();
  p.restore_energy_off = is_set(seg.quiet_energy_ratio) && !sim.controls().track_energy;
  if (p.restore_energy_off) sim.controls().track_energy = true;
  apply_controls(sim);
}

bool StressPath::stop_reached(const Simulation& sim, const Segment& seg, bool settled,
                              const UnbalancedRatio& unbalanced) const {
  const Progress& p = progress_;
  const Sample& now = record_.back();
  const int d = seg.drive_axis;
  if (!has_own_stop(seg)) return settled && unbalanced() < controls_.settle_unbalanced_ratio;
  if (is_set(seg.until_time) && now.time - record_[p.summary.first_sample].time >= seg.until_time)
    return true;
  if (seg.until_steps > 0 && sim.step_count() - p.start_step >= seg.until_steps) return true;
  if (is_set(seg.quiet_force_ratio) && unbalanced() < seg.quiet_force_ratio) return true;
  if (is_set(seg.quiet_energy_ratio) && sim.energy().elastic > 0.0 &&
      sim.kinetic_energy() < seg.quiet_energy_ratio * sim.energy().elastic)
    return true;
  if (p.branch != Branch::loading) return false;  // drive-axis criteria on loading only
  if (is_set(seg.until_strain) && now.strain[d] - p.strain_origin >= seg.until_strain) return true;
  if (is_set(seg.until_stress) && now.stress[d] >= seg.until_stress) return true;
  return is_set(seg.past_peak_strain) && now.strain[d] - p.peak_strain >= seg.past_peak_strain;
}

void StressPath::check_stall(const Simulation& sim, const Segment& seg, double servo_error,
                             const UnbalancedRatio& unbalanced) {
  Progress& p = progress_;
  if (!all_stress(seg) || has_own_stop(seg)) return;  // only segments that wait to settle
  for (int a = 0; a < 3; ++a)
    if (p.target[a] != seg.axes[a].stress) return;  // still ramping: the ramp is progress
  // How far from settled: both the servo error and the unbalanced forces must fall below their
  // bounds; progress is this distance falling.
  const double ratio = unbalanced();
  const double distance =
      std::max(servo_error / controls_.settle_tolerance, ratio / controls_.settle_unbalanced_ratio);
  if (distance < 0.99 * p.stall_best) {
    p.stall_best = distance;
    p.stall_since = sim.step_count();
    return;
  }
  if (sim.step_count() - p.stall_since <= controls_.stall_steps) return;
  const Vec3 stress = sim.wall_stresses();
  std::ostringstream os;
  os << "stress path segment '" << seg.name << "' stalled: for " << controls_.stall_steps
     << " steps neither its servo error (" << servo_error << ", settled below "
     << controls_.settle_tolerance << ") nor its unbalanced-force ratio (" << ratio << ", below "
     << controls_.settle_unbalanced_ratio << ") came closer (plate stresses " << stress[0] << ", "
     << stress[1] << ", " << stress[2] << " Pa against targets " << p.target[0] << ", "
     << p.target[1] << ", " << p.target[2]
     << " Pa); the plates cannot reach the targets (servo_max_velocity "
     << controls_.servo_max_velocity << " m/s, servo_relaxation " << controls_.servo_relaxation
     << ")";
  throw std::runtime_error(os.str());
}

// At a reversal: the unloading must end while the plates still press on the specimen.
void StressPath::check_cycle_reachable(const Segment& seg) const {
  const Progress& p = progress_;
  const Cycle& c = seg.cycles[p.next_cycle];
  if (c.unload_by < p.reversal_stress) return;
  std::ostringstream os;
  os << "stress path segment '" << seg.name << "', cycle " << p.next_cycle + 1 << ": unload_by "
     << c.unload_by << " Pa is not below the drive-axis stress at the reversal ("
     << p.reversal_stress << " Pa): the plates would leave the specimen before the unloading "
     << "ends; give a smaller unload_by";
  throw std::runtime_error(os.str());
}

void StressPath::end_segment(Simulation& sim) {
  Progress& p = progress_;
  const Segment& seg = segments_[p.segment];
  if (p.branch != Branch::loading) {  // the path ended inside a cycle
    if (p.reversal.reload_start == 0) p.reversal.reload_start = record_.size() - 1;
    p.reversal.reload_end = record_.size() - 1;
    reversals_.push_back(p.reversal);
  }
  // Targets of strain-controlled axes carry over as their present stress.
  for (int a = 0; a < 3; ++a)
    if (seg.axes[a].mode != AxisMode::stress) p.target[a] = record_.back().stress[a];
  if (p.restore_energy_off) sim.controls().track_energy = false;
  p.restore_energy_off = false;
  p.summary.last_sample = record_.size() - 1;
  p.summary.peak_differential_stress = p.peak;
  p.summary.steps = sim.step_count() - p.start_step;
  summaries_.push_back(p.summary);
  ++p.segment;
  p.in_segment = false;
}

void StressPath::advance(Simulation& sim, const StageCallback& on_stage,
                         const ResumePointCallback& after_stage) {
  Progress& p = progress_;
  while (p.segment < static_cast<int>(segments_.size())) {
    if (!p.in_segment) begin_segment(sim);
    const int si = p.segment;
    const Segment& seg = segments_[si];
    const bool stress_only = all_stress(seg);
    const int d = seg.drive_axis;
    // The segment's wall time leaves out after_stage (checkpoints).
    auto wall_clock = std::chrono::steady_clock::now();

    bool done = false;
    while (!done) {
      if (sim.step_count() - p.start_step > seg.max_steps) {
        std::ostringstream os;
        os << "stress path segment '" << seg.name << "' did not end within " << seg.max_steps
           << " steps (drive-axis strain " << sim.wall_strain()[d] << ", stress "
           << sim.wall_stresses()[d] << " Pa)";
        throw std::runtime_error(os.str());
      }
      // Ramp the servo targets.
      for (int i = 0; i < controls_.sample_interval; ++i) {
        bool changed = false;
        for (int a = 0; a < 3; ++a) {
          const AxisProgram& program = seg.axes[a];
          if (program.mode != AxisMode::stress || p.target[a] == program.stress) continue;
          if (program.stress_rate == 0.0) {
            p.target[a] = program.stress;
          } else {
            const double step = program.stress_rate * sim.timestep();
            p.target[a] = program.stress > p.target[a]
                              ? std::min(program.stress, p.target[a] + step)
                              : std::max(program.stress, p.target[a] - step);
          }
          changed = true;
        }
        if (changed) apply_controls(sim);
        sim.step();
      }
      Vec3 shown = p.target;
      for (int a = 0; a < 3; ++a)
        if (seg.axes[a].mode != AxisMode::stress) shown[a] = kUnset;
      sample(sim, si, p.branch, shown);
      const Sample& now = record_.back();
      const Sample& before = record_[record_.size() - 2];
      if (now.time > before.time)
        for (int a = 0; a < 3; ++a)
          p.summary.max_strain_rate =
              std::max(p.summary.max_strain_rate,
                       std::abs(now.strain[a] - before.strain[a]) / (now.time - before.time));

      // Servo error of the stress-controlled axes.
      double servo_error = 0.0;
      bool settled = true;
      for (int a = 0; a < 3; ++a) {
        const AxisProgram& program = seg.axes[a];
        if (program.mode != AxisMode::stress) continue;
        const double scale = std::max(std::abs(p.target[a]), controls_.servo_error_floor);
        const double err = std::abs(now.stress[a] - p.target[a]) / scale;
        servo_error = std::max(servo_error, err);
        if (p.target[a] != program.stress || err > controls_.settle_tolerance) settled = false;
      }
      p.servo_error_since_stage = std::max(p.servo_error_since_stage, servo_error);
      // The unbalanced-force ratio (a pass over every particle) at most once per sample.
      double ratio_now = kUnset;
      const UnbalancedRatio unbalanced = [&] {
        if (!is_set(ratio_now)) ratio_now = sim.unbalanced_force_ratio();
        return ratio_now;
      };
      check_stall(sim, seg, servo_error, unbalanced);
      p.summary.max_servo_error = std::max(p.summary.max_servo_error, servo_error);

      // Peak of the differential stress on loading branches.
      const double q = differential(now.stress, d);
      if (p.branch == Branch::loading && q > p.peak) {
        p.peak = q;
        p.peak_strain = now.strain[d];
        p.summary.peak_sample = record_.size() - 1;
      }

      // Unload–reload cycles.
      if (!stress_only) {
        if (p.branch == Branch::loading && p.next_cycle < seg.cycles.size()) {
          const Cycle& c = seg.cycles[p.next_cycle];
          const bool reached = is_set(c.at_strain) ? now.strain[d] - p.strain_origin >= c.at_strain
                                                   : now.stress[d] >= c.at_stress;
          if (reached) {
            p.branch = Branch::unloading;
            p.reversal_strain = now.strain[d];
            p.reversal_stress = now.stress[d];
            check_cycle_reachable(seg);
            p.reversal = Reversal{si, record_.size() - 1, 0, 0};
            record_.back().branch = Branch::unloading;
            apply_controls(sim);
          }
        } else if (p.branch == Branch::unloading &&
                   now.stress[d] <= p.reversal_stress - seg.cycles[p.next_cycle].unload_by) {
          p.branch = Branch::reloading;
          p.reversal.reload_start = record_.size() - 1;
          apply_controls(sim);
        } else if (p.branch == Branch::reloading && now.strain[d] >= p.reversal_strain) {
          p.branch = Branch::loading;
          p.reversal.reload_end = record_.size() - 1;
          reversals_.push_back(p.reversal);
          ++p.next_cycle;
          apply_controls(sim);
        }
      }

      done = stop_reached(sim, seg, settled, unbalanced);

      // Stages.
      const double coordinate = stage_coordinate(now);
      if (done || std::abs(coordinate - p.last_stage_coordinate) >= stages_.every) {
        p.last_stage_coordinate = coordinate;
        if (on_stage) {
          StageEvent ev;
          ev.stage = p.stage;
          ev.segment = si;
          ev.segment_spec = &seg;
          ev.sample = record_.size() - 1;
          ev.servo_error = p.servo_error_since_stage;
          ev.segment_end = done;
          on_stage(sim, ev);
        }
        ++p.stage;
        p.servo_error_since_stage = 0.0;
        p.summary.wall_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_clock).count();
        if (done) end_segment(sim);
        if (after_stage) after_stage(sim);
        wall_clock = std::chrono::steady_clock::now();
      }
    }
  }
}

// ---- saved state ---------------------------------------------------------------------------

namespace {

// 1: the first layout.
// 2: interior strain gauge; 3: energy switch; 4: stall detection
constexpr std::uint32_t kPathStateVersion = 4;

void put_summary(common::ByteWriter& w, const SegmentSummary& s) {
  w.put_string(s.name);
  w.put_size(s.first_sample);
  w.put_size(s.last_sample);
  w.put(s.peak_differential_stress);
  w.put_size(s.peak_sample);
  w.put(s.max_strain_rate);
  w.put(s.max_servo_error);
  w.put(s.steps);
  w.put(s.wall_seconds);
}

SegmentSummary get_summary(common::ByteReader& r) {
  SegmentSummary s;
  s.name = r.get_string();
  s.first_sample = r.get<std::uint64_t>();
  s.last_sample = r.get<std::uint64_t>();
  s.peak_differential_stress = r.get<double>();
  s.peak_sample = r.get<std::uint64_t>();
  s.max_strain_rate = r.get<double>();
  s.max_servo_error = r.get<double>();
  s.steps = r.get<std::int64_t>();
  s.wall_seconds = r.get<double>();
  return s;
}

void put_reversal(common::ByteWriter& w, const Reversal& v) {
  w.put<std::int32_t>(v.segment);
  w.put_size(v.unload_start);
  w.put_size(v.reload_start);
  w.put_size(v.reload_end);
}

Reversal get_reversal(common::ByteReader& r) {
  Reversal v;
  v.segment = r.get<std::int32_t>();
  v.unload_start = r.get<std::uint64_t>();
  v.reload_start = r.get<std::uint64_t>();
  v.reload_end = r.get<std::uint64_t>();
  return v;
}

Branch get_branch(common::ByteReader& r) {
  const auto b = r.get<std::uint8_t>();
  if (b > static_cast<std::uint8_t>(Branch::reloading))
    throw SnapshotError("stress path state is corrupt (branch " + std::to_string(b) + ")");
  return static_cast<Branch>(b);
}

}  // namespace

std::vector<unsigned char> StressPath::save_state() const {
  std::vector<unsigned char> out;
  common::ByteWriter w(out);
  w.put(kPathStateVersion);
  w.put_size(segments_.size());
  w.put_size(record_.size());
  for (const Sample& s : record_) {
    w.put(s.time);
    w.put(s.step);
    w.put(s.stress);
    w.put(s.strain);
    w.put(s.gauge_strain);
    w.put(s.target);
    w.put<std::int32_t>(s.segment);
    w.put(static_cast<std::uint8_t>(s.branch));
  }
  w.put_size(reversals_.size());
  for (const Reversal& v : reversals_) put_reversal(w, v);
  w.put_size(summaries_.size());
  for (const SegmentSummary& s : summaries_) put_summary(w, s);
  const Progress& p = progress_;
  w.put<std::int32_t>(p.segment);
  w.put_bool(p.in_segment);
  w.put<std::int32_t>(p.stage);
  w.put(p.length);
  w.put(p.target);
  put_summary(w, p.summary);
  w.put(p.start_step);
  w.put(p.strain_origin);
  w.put(p.last_stage_coordinate);
  w.put(p.servo_error_since_stage);
  w.put(static_cast<std::uint8_t>(p.branch));
  w.put_size(p.next_cycle);
  w.put(p.reversal_strain);
  w.put(p.reversal_stress);
  put_reversal(w, p.reversal);
  w.put(p.peak);
  w.put(p.peak_strain);
  w.put_bool(p.restore_energy_off);
  w.put(p.stall_best);
  w.put(p.stall_since);
  gauge_.save(w);
  return out;
}

void StressPath::restore_state(const std::vector<unsigned char>& bytes) {
  common::ByteReader r(bytes.data(), bytes.size());
  auto corrupt = [](const std::string& what) {
    throw SnapshotError("stress path state is corrupt (" + what + ")");
  };
  const auto version = r.get<std::uint32_t>();
  if (version != kPathStateVersion)
    throw SnapshotError("stress path state of format version " + std::to_string(version) +
                        "; this build reads version " + std::to_string(kPathStateVersion));
  const std::size_t segments = r.get<std::uint64_t>();
  if (segments != segments_.size())
    throw SnapshotError("stress path state of a path with " + std::to_string(segments) +
                        " segments; this path has " + std::to_string(segments_.size()));
  // Bytes per sample: 2 scalars, 4 vectors, segment and branch.
  std::vector<Sample> record(r.get_size(2 * 8 + 4 * sizeof(Vec3) + 4 + 1));
  for (Sample& s : record) {
    s.time = r.get<double>();
    s.step = r.get<std::int64_t>();
    s.stress = r.get<Vec3>();
    s.strain = r.get<Vec3>();
    s.gauge_strain = r.get<Vec3>();
    s.target = r.get<Vec3>();
    s.segment = r.get<std::int32_t>();
    s.branch = get_branch(r);
    if (s.segment < 0 || s.segment >= static_cast<int>(segments)) corrupt("sample segment");
  }
  if (record.empty()) corrupt("empty record");
  auto check_sample = [&](std::size_t i) {
    if (i >= record.size()) corrupt("record index out of range");
  };
  std::vector<Reversal> reversals(r.get_size(4 + 3 * 8));
  for (Reversal& v : reversals) {
    v = get_reversal(r);
    check_sample(v.unload_start);
    check_sample(v.reload_start);
    check_sample(v.reload_end);
  }
  std::vector<SegmentSummary> summaries(r.get_size(1));
  for (SegmentSummary& s : summaries) {
    s = get_summary(r);
    check_sample(s.first_sample);
    check_sample(s.last_sample);
    check_sample(s.peak_sample);
  }
  Progress p;
  p.segment = r.get<std::int32_t>();
  p.in_segment = r.get_bool();
  p.stage = r.get<std::int32_t>();
  p.length = r.get<Vec3>();
  p.target = r.get<Vec3>();
  p.summary = get_summary(r);
  p.start_step = r.get<std::int64_t>();
  p.strain_origin = r.get<double>();
  p.last_stage_coordinate = r.get<double>();
  p.servo_error_since_stage = r.get<double>();
  p.branch = get_branch(r);
  p.next_cycle = r.get<std::uint64_t>();
  p.reversal_strain = r.get<double>();
  p.reversal_stress = r.get<double>();
  p.reversal = get_reversal(r);
  p.peak = r.get<double>();
  p.peak_strain = r.get<double>();
  p.restore_energy_off = r.get_bool();
  p.stall_best = r.get<double>();
  p.stall_since = r.get<std::int64_t>();
  StrainGauge gauge = StrainGauge::load(r);
  if (r.remaining() != 0) corrupt("trailing data");
  if (p.segment < 0 || p.segment > static_cast<int>(segments) ||
      (p.in_segment && p.segment == static_cast<int>(segments)) || p.stage < 0)
    corrupt("segment or stage out of range");
  if (summaries.size() != static_cast<std::size_t>(p.segment)) corrupt("segment summaries");
  if (p.in_segment &&
      (p.next_cycle > segments_[p.segment].cycles.size() ||
       (p.branch != Branch::loading && p.next_cycle == segments_[p.segment].cycles.size())))
    corrupt("cycle index");
  record_ = std::move(record);
  reversals_ = std::move(reversals);
  summaries_ = std::move(summaries);
  progress_ = p;
  gauge_ = std::move(gauge);
  resumable_ = true;
}

Segment hydrostatic_segment(double stress, double stress_rate) {
  Segment s;
  s.name = "hydrostatic";
  for (auto& a : s.axes) a = AxisProgram::hold_stress(stress, stress_rate);
  return s;
}

std::vector<Segment> triaxial_path(double confining_stress, double stress_rate, double strain_rate,
                                   double until_strain, double past_peak_strain) {
  Segment load;
  load.name = "triaxial";
  load.axes = {AxisProgram::hold_stress(confining_stress),
               AxisProgram::hold_stress(confining_stress), AxisProgram::strain(strain_rate)};
  load.until_strain = until_strain;
  load.past_peak_strain = past_peak_strain;
  return {hydrostatic_segment(confining_stress, stress_rate), load};
}

std::vector<Segment> uniaxial_strain_path(double initial_stress, double stress_rate,
                                          double strain_rate, double until_strain) {
  Segment load;
  load.name = "uniaxial-strain";
  load.axes = {AxisProgram::strain(0.0), AxisProgram::strain(0.0),
               AxisProgram::strain(strain_rate)};
  load.until_strain = until_strain;
  return {hydrostatic_segment(initial_stress, stress_rate), load};
}

BondCounts count_bonds(const Simulation& sim) {
  BondCounts out;
  const State& st = sim.state();
  if (const auto* h = std::get_if<HistoryArray<LiFjaerLaw>>(&st.pair_history)) {
    for (std::size_t k = 0; k < h->history.size(); ++k) {
      if (!st.pair_active[k]) continue;
      switch (h->history[k].state) {
        case LiFjaerLaw::State::bonded:
          ++out.bonded;
          break;
        case LiFjaerLaw::State::broken:
          ++out.broken_in_contact;
          break;
        case LiFjaerLaw::State::unbonded:
          ++out.unbonded_in_contact;
          break;
      }
    }
  }
  return out;
}

double contact_coordination(const Simulation& sim) {
  const State& st = sim.state();
  long c = 0;
  for (std::uint8_t a : st.pair_active) c += a ? 1 : 0;
  return st.id.empty() ? 0.0 : 2.0 * double(c) / double(st.id.size());
}

double plastic_deformation_indicator(const Simulation& sim, bool squared) {
  const State& st = sim.state();
  const auto* h = std::get_if<HistoryArray<LiFjaerLaw>>(&st.pair_history);
  if (!h) return 0.0;
  double sum = 0.0;
  long n = 0;
  const int count = static_cast<int>(st.id.size());
  for (int i = 0; i < count; ++i)
    for (int k = st.pair_start[i]; k < st.pair_start[i + 1]; ++k) {
      if (!st.pair_active[k]) continue;
      const int j = st.pair_j[k];
      const Vec3 d = st.position[j] - st.position[i];
      const double dl = d.norm();
      const double projection = squared ? (d[2] / dl) * (d[2] / dl) : std::abs(d[2]) / dl;
      sum += h->history[k].plastic_overlap / (st.radius[i] + st.radius[j]) * projection;
      ++n;
    }
  return n > 0 ? sum / double(n) : 0.0;
}

double inertial_number(double strain_rate, double mean_diameter, double density,
                       double mean_stress) {
  if (!(mean_stress > 0.0)) return std::numeric_limits<double>::infinity();
  return std::abs(strain_rate) * mean_diameter * std::sqrt(density / mean_stress);
}

}  // namespace grainwave::lab
