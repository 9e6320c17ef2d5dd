#include "lab/probe.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "lab/probe_support.hpp"

namespace grainwave::lab {

using dem::Box;
using dem::Controls;
using dem::Model;
using dem::Simulation;
using dem::Snapshot;
using dem::Vec3;
using dem::Wall;
namespace {

using detail::hold_walls;
using detail::RestoreGuard;
using detail::set_freeze_plasticity;
using detail::settle;
using detail::SettleOutcome;

constexpr double kPi = std::numbers::pi;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("probe: " + what);
}

int other_axis(int axis, int k) {
  return (axis + k) % 3;
}

}  // namespace

double local_damping_for_quality(double quality_factor) {
  if (!(quality_factor > 0.0) || std::isinf(quality_factor)) return 0.0;
  return std::tanh(kPi / (2.0 * quality_factor));
}

double mean_diameter(const Simulation& sim) {
  const auto& r = sim.model().radius;
  double sum = 0.0;
  for (double ri : r) sum += ri;
  return r.empty() ? 0.0 : 2.0 * sum / double(r.size());
}

double specimen_density(const Simulation& sim) {
  const Model& m = sim.model();
  double mass = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i)
    mass += 4.0 / 3.0 * kPi * m.radius[i] * m.radius[i] * m.radius[i] * m.density[i];
  const Box b = sim.wall_box();
  const Vec3 size = b.hi - b.lo;
  return mass / (size[0] * size[1] * size[2]);
}

Transducers make_transducers(const Simulation& sim, const TransducerOptions& o) {
  require(o.axis >= 0 && o.axis <= 2,
          "transducer axis must be 0 (x), 1 (y) or 2 (z), got " + std::to_string(o.axis));
  const double d = mean_diameter(sim);
  const double thickness = o.slab_thickness > 0.0 ? o.slab_thickness : 2.0 * d;
  const double margin = o.lateral_margin > 0.0 ? o.lateral_margin : d;
  const Box box = sim.wall_box();
  const int a = o.axis;
  const double length = box.hi[a] - box.lo[a];
  const double t_centre = box.lo[a] + o.transmitter_position * length;
  const double r_centre = box.lo[a] + o.receiver_position * length;
  auto inside = [&](double c) {
    return c - 0.5 * thickness >= box.lo[a] && c + 0.5 * thickness <= box.hi[a];
  };
  require(inside(t_centre), "transmitter_position " + std::to_string(o.transmitter_position) +
                                " puts the transmitter slab outside the specimen");
  require(inside(r_centre), "receiver_position " + std::to_string(o.receiver_position) +
                                " puts the receiver slab outside the specimen");
  require(std::abs(r_centre - t_centre) >= thickness,
          "transmitter and receiver slabs overlap (positions " +
              std::to_string(o.transmitter_position) + ", " + std::to_string(o.receiver_position) +
              ", slab_thickness " + std::to_string(thickness) + " m)");

  Transducers t;
  t.axis = a;
  const int b = other_axis(a, 1), c = other_axis(a, 2);
  const double margin_b = o.axis_margin[b] >= 0.0 ? o.axis_margin[b] : margin;
  const double margin_c = o.axis_margin[c] >= 0.0 ? o.axis_margin[c] : margin;
  const double rx_margin_b =
      o.receiver_axis_margin[b] >= 0.0 ? o.receiver_axis_margin[b] : margin_b;
  const double rx_margin_c =
      o.receiver_axis_margin[c] >= 0.0 ? o.receiver_axis_margin[c] : margin_c;
  auto within = [&](const Vec3& x, double mb, double mc) {
    return x[b] >= box.lo[b] + mb && x[b] <= box.hi[b] - mb && x[c] >= box.lo[c] + mc &&
           x[c] <= box.hi[c] - mc;
  };
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    const Vec3 x = sim.position(id);
    if (std::abs(x[a] - t_centre) <= 0.5 * thickness && within(x, margin_b, margin_c))
      t.transmitter.push_back(id);
    if (std::abs(x[a] - r_centre) <= 0.5 * thickness && within(x, rx_margin_b, rx_margin_c))
      t.receiver.push_back(id);
  }
  require(!t.transmitter.empty() && !t.receiver.empty(),
          "a transducer slab holds no element (slab_thickness " + std::to_string(thickness) +
              " m, lateral margins " + std::to_string(margin_b) + ", " + std::to_string(margin_c) +
              " m)");
  auto centroid = [&](const std::vector<std::int32_t>& ids) {
    double s = 0.0;
    for (auto id : ids) s += sim.position(id)[a];
    return s / double(ids.size());
  };
  t.transmitter_plane = centroid(t.transmitter);
  t.receiver_plane = centroid(t.receiver);
  t.centroid_distance = std::abs(t.receiver_plane - t.transmitter_plane);
  const bool forward = t.receiver_plane > t.transmitter_plane;
  double front =
      forward ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (auto id : t.transmitter)
    front = forward ? std::max(front, sim.position(id)[a]) : std::min(front, sim.position(id)[a]);
  t.front_distance = std::abs(t.receiver_plane - front);
  t.distance = t.front_distance;
  return t;
}

namespace {

void check_probe_options(const ProbeOptions& o) {
  require(!o.axes.empty(), "no probe axis given");
  require(o.compressional_waves || o.shear_waves, "neither P nor S pulses asked for");
  for (int a : o.axes)
    require(!o.shear_waves || o.shear_polarization < 0 ||
                (o.shear_polarization <= 2 && o.shear_polarization != a),
            "shear_polarization must be -1 (both) or an axis across every probe axis, got " +
                std::to_string(o.shear_polarization));
  for (int a : o.axes)
    require(a >= 0 && a <= 2, "probe axis must be 0 (x), 1 (y) or 2 (z), got " + std::to_string(a));
  require(o.p_frequency > 0.0 && o.s_frequency > 0.0, "pulse frequencies must be > 0");
  require(o.strain_amplitude > 0.0, "strain_amplitude must be > 0");
  require(o.steps_per_period >= 20, "steps_per_period must be >= 20 (docs/theory.md §7.1), got " +
                                        std::to_string(o.steps_per_period));
  require(o.record_factor >= 1.0, "record_factor must be >= 1");
  require(o.onset_fraction > 0.0 && o.onset_fraction < 1.0, "onset_fraction must be in (0, 1)");
  require(o.min_velocity > 0.0, "min_velocity must be > 0");
}

// What every pulse of a probe shares: the transducer groups, the amplitudes v0 = ε d̄ π f, the
// time steps and the held state the pulses start from.
struct ProbeSetup {
  std::vector<std::array<int, 2>> groups;  // per axis: transmitter, receiver
  double p_amplitude = 0.0, s_amplitude = 0.0;
  double p_timestep = 0.0, s_timestep = 0.0;
  double settle_force_ratio = 0.0;
};

// The receivers are quiet when none drifts along a polarization faster than background_fraction
// of that pulse's amplitude: the automatic criterion for the silent twin. Settling a few hundred
// steps longer is cheaper than a twin, which doubles the cost of every record it serves.
bool receivers_quiet(const Simulation& sim, const ProbeOptions& o, const ProbeSetup& setup) {
  for (std::size_t ai = 0; ai < o.axes.size(); ++ai) {
    const Vec3 v = sim.mean_velocity(setup.groups[ai][1]);
    for (int b = 0; b < 3; ++b) {
      const bool is_p = b == o.axes[ai];
      if (is_p ? !o.compressional_waves
               : !o.shear_waves || (o.shear_polarization >= 0 && b != o.shear_polarization))
        continue;
      if (std::abs(v[b]) > o.background_fraction * (is_p ? setup.p_amplitude : setup.s_amplitude))
        return false;
    }
  }
  return true;
}

// Settles the held stage and sizes each pulse's Δt: steps_per_period of its own period, never
// above the true-mass critical step (the S pulse's longer period then needs fewer steps).
void settle_held_stage(Simulation& sim, const ProbeOptions& o, ProbeSetup& setup,
                       ProbeResult& result) {
  const bool settle_quiet =
      o.subtract_background == BackgroundSubtraction::automatic && o.settle_quiet_steps > 0;
  auto quiet = [&] { return receivers_quiet(sim, o, setup); };
  const SettleOutcome settled = settle(
      sim, o.settle_damping, o.settle_min_steps, o.settle_max_steps, o.settle_force_ratio,
      settle_quiet ? std::function<bool()>(quiet) : std::function<bool()>(), o.settle_quiet_steps);
  result.settle_steps = settled.steps;
  result.settle_force_ratio = settled.force_ratio;
  setup.settle_force_ratio = settled.force_ratio;
  result.settle_quiet = quiet();
  result.critical_timestep = sim.state().dt;
  double total_mass = 0.0;
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) total_mass += sim.mass(id);
  result.background_velocity = std::sqrt(2.0 * sim.kinetic_energy() / total_mass);
  setup.p_timestep = std::min(result.critical_timestep, 1.0 / (o.p_frequency * o.steps_per_period));
  setup.s_timestep = std::min(result.critical_timestep, 1.0 / (o.s_frequency * o.steps_per_period));
  result.timestep = !o.shear_waves           ? setup.p_timestep
                    : !o.compressional_waves ? setup.s_timestep
                                             : std::min(setup.p_timestep, setup.s_timestep);
}

// The silent twin: the held state without the pulse, stepped in lockstep, its transmitter held
// at rest while the pulse lasts (hold_period). Both S pulses of an axis hold it equally long, so
// one twin and its record serve both (the record is extended when the second is longer).
struct SilentTwin {
  std::optional<Simulation> sim;
  double hold_period = 0.0;
  bool held = false;
  std::vector<Vec3> receiver;     // its receiver mean velocity at every step
  std::vector<Vec3> transmitter;  // its transmitter mean velocity at every step

  // A fresh twin of `pulsed` unless this one holds its transmitter for `period` already.
  void start(const Simulation& pulsed, double period) {
    if (sim && hold_period == period) return;
    sim.emplace(pulsed);
    hold_period = period;
    held = false;
    receiver.clear();
    transmitter.clear();
  }

  // The twin's receiver velocity at step k (stepping it on first use; its transmitter's velocity
  // at that step is then transmitter[k]).
  Vec3 background(int k, double dt, int transmitter_group, int receiver_group, int& steps) {
    while (static_cast<int>(receiver.size()) <= k) {
      const double t = (receiver.size() + 0.5) * dt;
      // The twin's transmitter is held at rest meanwhile: both systems then carry the same
      // constraints, and their difference is exactly the response to the pulse (linear limit);
      // a free twin transmitter would leave its drift out of the pulsed one.
      if (t < hold_period) {
        sim->prescribe_velocity(transmitter_group, Vec3::Zero());
        held = true;
      } else if (held) {
        sim->release_group(transmitter_group);
        held = false;
      }
      sim->step();
      ++steps;
      receiver.push_back(sim->mean_velocity(receiver_group));
      transmitter.push_back(sim->mean_velocity(transmitter_group));
    }
    return receiver[k];
  }
};

// The pulse directions of axis a: P, then S along the asked polarizations.
std::vector<PulseDirection> pulse_directions(const ProbeOptions& o, int a) {
  std::vector<PulseDirection> directions;
  if (o.compressional_waves) directions.push_back({a, a});
  if (o.shear_waves)
    for (int k : {1, 2})
      if (o.shear_polarization < 0 || o.shear_polarization == other_axis(a, k))
        directions.push_back({a, other_axis(a, k)});
  return directions;
}

// One pulse from the held state: the transmitter driven by a single sine cycle, the receiver
// recorded until the arrival's record_factor or, if it never arrives, min_velocity's.
ProbeTrace record_pulse(Simulation& sim, const ProbeOptions& o, const ProbeSetup& setup,
                        const Transducers& td, std::array<int, 2> group, PulseDirection dir,
                        SilentTwin& twin, ProbeResult& result) {
  Controls& c = sim.controls();
  c.local_damping = result.local_damping;
  c.density_scaling = false;
  c.fixed_timestep = dir.is_p() ? setup.p_timestep : setup.s_timestep;
  c.track_energy = o.track_slip;
  ProbeTrace tr;
  tr.direction = dir;
  tr.frequency = dir.is_p() ? o.p_frequency : o.s_frequency;
  tr.amplitude = dir.is_p() ? setup.p_amplitude : setup.s_amplitude;
  tr.dt = c.fixed_timestep;
  tr.distance = td.distance;
  tr.front_distance = td.front_distance;
  tr.centroid_distance = td.centroid_distance;
  tr.onset_time = std::numeric_limits<double>::quiet_NaN();
  tr.contacts_before = sim.contact_count();
  const double slip_before = sim.energy().friction;
  const auto [transmitter, receiver] = group;
  const int cross_a = other_axis(dir.polarization, 1), cross_b = other_axis(dir.polarization, 2);
  const double period = 1.0 / tr.frequency;
  const double omega = 2.0 * kPi * tr.frequency;
  const double onset_level = o.onset_fraction * tr.amplitude;
  // A strongly attenuated arrival may never reach onset_level: the record then ends as if the
  // wave had arrived at min_velocity.
  const double slowest_record = o.record_factor * tr.distance / o.min_velocity + 2.0 * period;
  const double drift = std::abs(sim.mean_velocity(receiver)[dir.polarization]);
  tr.background_subtracted = o.subtract_background == BackgroundSubtraction::always ||
                             (o.subtract_background == BackgroundSubtraction::automatic &&
                              (!(setup.settle_force_ratio <= o.settle_force_ratio) ||
                               drift > o.background_fraction * tr.amplitude));
  if (tr.background_subtracted) twin.start(sim, period);
  bool prescribed = false;
  for (int k = 0; k < o.max_record_steps; ++k) {
    // Leapfrog: the velocity set for this step is v_{k+½}, at (k + ½) Δt.
    const double t_mid = (k + 0.5) * tr.dt;
    double v_source = 0.0;
    if (t_mid < period) {
      v_source = tr.amplitude * std::sin(omega * t_mid);
      Vec3 v = Vec3::Zero();
      v[dir.polarization] = v_source;
      sim.prescribe_velocity(transmitter, v);
      prescribed = true;
    } else if (prescribed) {
      sim.release_group(transmitter);
      prescribed = false;
    }
    sim.step();
    Vec3 v_rx = sim.mean_velocity(receiver);
    double v_tx = sim.mean_velocity(transmitter)[dir.polarization];
    if (tr.background_subtracted) {
      const Vec3 v_bg = twin.background(k, tr.dt, transmitter, receiver, result.silent_twin_steps);
      tr.receiver_background.push_back(v_bg[dir.polarization]);
      v_rx -= v_bg;
      v_tx -= twin.transmitter[k][dir.polarization];
    }
    tr.source.push_back(v_source);
    tr.transmitter.push_back(v_tx);
    tr.receiver.push_back(v_rx[dir.polarization]);
    tr.receiver_cross_a.push_back(v_rx[cross_a]);
    tr.receiver_cross_b.push_back(v_rx[cross_b]);
    tr.peak_receiver_velocity =
        std::max(tr.peak_receiver_velocity, std::abs(v_rx[dir.polarization]));
    if (std::isnan(tr.onset_time) && std::abs(v_rx[dir.polarization]) >= onset_level)
      tr.onset_time = t_mid;
    const double elapsed = (k + 1) * tr.dt;
    if (!std::isnan(tr.onset_time) && elapsed >= o.record_factor * tr.onset_time + 2.0 * period)
      break;
    if (elapsed >= slowest_record) break;
  }
  if (prescribed) sim.release_group(transmitter);
  tr.contacts_after = sim.contact_count();
  tr.slip_work = sim.energy().friction - slip_before;
  return tr;
}

}  // namespace

ProbeResult probe(Simulation& sim, const ProbeOptions& o) {
  check_probe_options(o);
  ProbeResult result;
  result.quality_factor = o.quality_factor;
  result.local_damping = local_damping_for_quality(o.quality_factor);
  result.density = specimen_density(sim);
  const Box box = sim.wall_box();
  for (int a = 0; a < 3; ++a) result.box_size[a] = box.hi[a] - box.lo[a];
  const double diameter = mean_diameter(sim);

  RestoreGuard guard(sim);
  hold_walls(sim);
  result.plasticity_frozen = o.freeze_plasticity && set_freeze_plasticity(sim, true);

  // Transducers of the held stage, as groups of the (restored-afterwards) state.
  ProbeSetup setup;
  for (int a : o.axes) {
    TransducerOptions to = o.transducers;
    to.axis = a;
    result.transducers.push_back(make_transducers(sim, to));
    setup.groups.push_back({sim.define_group(result.transducers.back().transmitter),
                            sim.define_group(result.transducers.back().receiver)});
  }
  setup.p_amplitude = o.strain_amplitude * diameter * kPi * o.p_frequency;
  setup.s_amplitude = o.strain_amplitude * diameter * kPi * o.s_frequency;
  settle_held_stage(sim, o, setup, result);
  const Snapshot held = sim.snapshot();

  bool first = true;
  for (std::size_t ai = 0; ai < o.axes.size(); ++ai) {
    SilentTwin twin;
    for (const PulseDirection& dir : pulse_directions(o, o.axes[ai])) {
      if (!first) sim.restore(held);
      first = false;
      result.traces.push_back(
          record_pulse(sim, o, setup, result.transducers[ai], setup.groups[ai], dir, twin, result));
    }
  }
  return result;  // the guard restores the law and the state of the call
}

TangentResult elastic_tangent(Simulation& sim, const TangentOptions& o) {
  require(o.axis >= 0 && o.axis <= 2, "tangent axis must be 0, 1 or 2");
  require(o.strain_increment != 0.0 && std::abs(o.strain_increment) < 1e-2,
          "strain_increment must be non-zero and small");
  require(o.load_steps > 0, "load_steps must be > 0");
  TangentResult out;
  out.axis = o.axis;
  const int a = o.axis;
  RestoreGuard guard(sim);
  hold_walls(sim);
  if (o.freeze_plasticity) set_freeze_plasticity(sim, true);

  settle(sim, o.damping, o.relax_min_steps, o.relax_max_steps, o.relax_force_ratio);
  const Box box = sim.wall_box();
  const double margin = o.interior_margin > 0.0 ? o.interior_margin : 1.5 * mean_diameter(sim);
  std::vector<std::int32_t> interior;
  std::vector<double> x0;
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    const Vec3 x = sim.position(id);
    if (((x - box.lo).array() > margin).all() && ((box.hi - x).array() > margin).all()) {
      interior.push_back(id);
      x0.push_back(x[a]);
    }
  }
  require(interior.size() >= 2, "no interior elements for the tangent strain fit");
  const Vec3 sigma0 = sim.wall_stresses();
  const Vec3 wall_strain0 = sim.wall_strain();

  // Both plates of the axis move inward by ε L / 2 at constant speed, then stop.
  const double dt = sim.state().dt;
  sim.controls().fixed_timestep = dt;
  const double speed = o.strain_increment * (box.hi[a] - box.lo[a]) / (2.0 * o.load_steps * dt);
  sim.set_wall_velocity(static_cast<Wall>(2 * a), speed);
  sim.set_wall_velocity(static_cast<Wall>(2 * a + 1), -speed);
  sim.run(o.load_steps);
  hold_walls(sim);
  const SettleOutcome relaxed =
      settle(sim, o.damping, o.relax_min_steps, o.relax_max_steps, o.relax_force_ratio);
  out.relax_steps = relaxed.steps;
  out.force_ratio = relaxed.force_ratio;

  // Least-squares slope of the displacement along the axis against the position along it.
  double mean_x = 0.0, mean_u = 0.0;
  std::vector<double> u(interior.size());
  for (std::size_t i = 0; i < interior.size(); ++i) {
    u[i] = sim.position(interior[i])[a] - x0[i];
    mean_x += x0[i];
    mean_u += u[i];
  }
  mean_x /= double(interior.size());
  mean_u /= double(interior.size());
  double sxx = 0.0, sxu = 0.0;
  for (std::size_t i = 0; i < interior.size(); ++i) {
    sxx += (x0[i] - mean_x) * (x0[i] - mean_x);
    sxu += (x0[i] - mean_x) * (u[i] - mean_u);
  }
  require(sxx > 0.0, "interior elements span no length along the tangent axis");
  out.strain = -sxu / sxx;  // compression positive
  out.wall_strain = sim.wall_strain()[a] - wall_strain0[a];
  const Vec3 sigma1 = sim.wall_stresses();
  for (int b = 0; b < 3; ++b) {
    out.stress_increment[b] = sigma1[b] - sigma0[b];
    out.stiffness[b] = out.stress_increment[b] / out.strain;
  }
  return out;
}

}  // namespace grainwave::lab
