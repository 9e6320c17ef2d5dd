#include "dem/stress_path.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grainwave::dem {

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
  const bool stop_given =
      is_set(s.until_strain) || is_set(s.until_stress) || is_set(s.past_peak_strain);
  if (!all_stress(s) && !stop_given)
    fail("a strain-controlled segment needs until_strain, until_stress or past_peak_strain");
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
  s.target = target;
  s.segment = segment;
  s.branch = branch;
  record_.push_back(s);
}

void StressPath::run(Simulation& sim, const StageCallback& on_stage) {
  record_.clear();
  reversals_.clear();
  summaries_.clear();
  sim.reset_strain_reference();
  const Box reference = sim.wall_box();
  const Vec3 length = reference.hi - reference.lo;
  // Servo targets carry over from segment to segment; they start at the present plate stresses.
  Vec3 target = sim.wall_stresses();
  int stage = 0;
  sample(sim, 0, Branch::loading, target);

  for (int si = 0; si < static_cast<int>(segments_.size()); ++si) {
    const Segment& seg = segments_[si];
    const auto wall_clock = std::chrono::steady_clock::now();
    SegmentSummary summary;
    summary.name = seg.name;
    summary.first_sample = record_.size() - 1;
    const bool stress_only = all_stress(seg);
    const int d = seg.drive_axis;
    const std::int64_t start_step = sim.step_count();
    // Strains of the stop criteria and cycles count from the start of the segment.
    const double strain_origin = record_.back().strain[d];

    // Stage coordinate: drive-axis strain / stress, or ε_v / σ_m in an all-stress segment.
    auto stage_coordinate = [&](const Sample& s) {
      if (stages_.measure == StageRule::Measure::strain)
        return stress_only ? s.volumetric_strain() : s.strain[d];
      return stress_only ? s.mean_stress() : s.stress[d];
    };
    double last_stage_coordinate = stage_coordinate(record_.back());
    double servo_error_since_stage = 0.0;

    // Cycle state.
    Branch branch = Branch::loading;
    std::size_t next_cycle = 0;
    double reversal_strain = 0.0, reversal_stress = 0.0;
    Reversal reversal;
    double peak = -std::numeric_limits<double>::infinity();
    double peak_strain = 0.0;

    auto set_controls = [&]() {
      for (int a = 0; a < 3; ++a) {
        const AxisProgram& p = seg.axes[a];
        const Wall lo = static_cast<Wall>(2 * a), hi = static_cast<Wall>(2 * a + 1);
        if (p.mode == AxisMode::stress) {
          sim.set_wall_servo(lo, target[a], controls_.servo_relaxation,
                             controls_.servo_max_velocity);
          sim.set_wall_servo(hi, target[a], controls_.servo_relaxation,
                             controls_.servo_max_velocity);
        } else {
          double rate = p.strain_rate;
          if (a == d && branch == Branch::unloading) rate = -rate;
          // ε = (L0 − L)/L0: each plate moves inwards at ε̇ L0 / 2.
          const double v = 0.5 * rate * length[a];
          sim.set_wall_velocity(lo, v);
          sim.set_wall_velocity(hi, -v);
        }
      }
    };
    set_controls();

    bool done = false;
    while (!done) {
      if (sim.step_count() - start_step > seg.max_steps) {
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
          const AxisProgram& p = seg.axes[a];
          if (p.mode != AxisMode::stress || target[a] == p.stress) continue;
          if (p.stress_rate == 0.0) {
            target[a] = p.stress;
          } else {
            const double step = p.stress_rate * sim.timestep();
            target[a] = p.stress > target[a] ? std::min(p.stress, target[a] + step)
                                             : std::max(p.stress, target[a] - step);
          }
          changed = true;
        }
        if (changed) set_controls();
        sim.step();
      }
      Vec3 shown = target;
      for (int a = 0; a < 3; ++a)
        if (seg.axes[a].mode != AxisMode::stress) shown[a] = kUnset;
      sample(sim, si, branch, shown);
      const Sample& now = record_.back();
      const Sample& before = record_[record_.size() - 2];
      if (now.time > before.time)
        for (int a = 0; a < 3; ++a)
          summary.max_strain_rate =
              std::max(summary.max_strain_rate,
                       std::abs(now.strain[a] - before.strain[a]) / (now.time - before.time));

      // Servo error of the stress-controlled axes.
      double servo_error = 0.0;
      bool settled = true;
      for (int a = 0; a < 3; ++a) {
        const AxisProgram& p = seg.axes[a];
        if (p.mode != AxisMode::stress) continue;
        const double scale = std::max(std::abs(target[a]), controls_.servo_error_floor);
        const double err = std::abs(now.stress[a] - target[a]) / scale;
        servo_error = std::max(servo_error, err);
        if (target[a] != p.stress || err > controls_.settle_tolerance) settled = false;
      }
      servo_error_since_stage = std::max(servo_error_since_stage, servo_error);
      summary.max_servo_error = std::max(summary.max_servo_error, servo_error);

      // Peak of the differential stress on loading branches.
      const double q = differential(now.stress, d);
      if (branch == Branch::loading && q > peak) {
        peak = q;
        peak_strain = now.strain[d];
        summary.peak_sample = record_.size() - 1;
      }

      // Unload–reload cycles.
      if (!stress_only) {
        if (branch == Branch::loading && next_cycle < seg.cycles.size()) {
          const Cycle& c = seg.cycles[next_cycle];
          const bool reached = is_set(c.at_strain) ? now.strain[d] - strain_origin >= c.at_strain
                                                   : now.stress[d] >= c.at_stress;
          if (reached) {
            branch = Branch::unloading;
            reversal_strain = now.strain[d];
            reversal_stress = now.stress[d];
            reversal = Reversal{si, record_.size() - 1, 0, 0};
            record_.back().branch = Branch::unloading;
            set_controls();
          }
        } else if (branch == Branch::unloading &&
                   now.stress[d] <= reversal_stress - seg.cycles[next_cycle].unload_by) {
          branch = Branch::reloading;
          reversal.reload_start = record_.size() - 1;
          set_controls();
        } else if (branch == Branch::reloading && now.strain[d] >= reversal_strain) {
          branch = Branch::loading;
          reversal.reload_end = record_.size() - 1;
          reversals_.push_back(reversal);
          ++next_cycle;
          set_controls();
        }
      }

      // Stop criteria.
      if (stress_only) {
        done = settled && sim.unbalanced_force_ratio() < controls_.settle_unbalanced_ratio;
      } else if (branch == Branch::loading) {
        if (is_set(seg.until_strain) && now.strain[d] - strain_origin >= seg.until_strain)
          done = true;
        if (is_set(seg.until_stress) && now.stress[d] >= seg.until_stress) done = true;
        if (is_set(seg.past_peak_strain) && now.strain[d] - peak_strain >= seg.past_peak_strain)
          done = true;
      }

      // Stages.
      const double coordinate = stage_coordinate(now);
      if (done || std::abs(coordinate - last_stage_coordinate) >= stages_.every) {
        last_stage_coordinate = coordinate;
        if (on_stage) {
          StageEvent ev;
          ev.stage = stage;
          ev.segment = si;
          ev.segment_spec = &seg;
          ev.sample = record_.size() - 1;
          ev.servo_error = servo_error_since_stage;
          ev.segment_end = done;
          on_stage(sim, ev);
        }
        ++stage;
        servo_error_since_stage = 0.0;
      }
    }
    if (branch != Branch::loading) {  // the path ended inside a cycle
      if (reversal.reload_start == 0) reversal.reload_start = record_.size() - 1;
      reversal.reload_end = record_.size() - 1;
      reversals_.push_back(reversal);
    }
    // Targets of strain-controlled axes carry over as their present stress.
    for (int a = 0; a < 3; ++a)
      if (seg.axes[a].mode != AxisMode::stress) target[a] = record_.back().stress[a];
    summary.last_sample = record_.size() - 1;
    summary.peak_differential_stress = peak;
    summary.steps = sim.step_count() - start_step;
    summary.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_clock).count();
    summaries_.push_back(summary);
  }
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
#if defined(GRAINWAVE_WITH_LI_FJAER)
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
#else
  (void)sim;
#endif
  return out;
}

double contact_coordination(const Simulation& sim) {
  const State& st = sim.state();
  long c = 0;
  for (std::uint8_t a : st.pair_active) c += a ? 1 : 0;
  return st.id.empty() ? 0.0 : 2.0 * double(c) / double(st.id.size());
}

double plastic_deformation_indicator(const Simulation& sim, bool squared) {
#if defined(GRAINWAVE_WITH_LI_FJAER)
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
#else
  (void)sim;
  (void)squared;
  return 0.0;
#endif
}

double inertial_number(double strain_rate, double mean_diameter, double density,
                       double mean_stress) {
  if (!(mean_stress > 0.0)) return std::numeric_limits<double>::infinity();
  return std::abs(strain_rate) * mean_diameter * std::sqrt(density / mean_stress);
}

}  // namespace grainwave::dem
