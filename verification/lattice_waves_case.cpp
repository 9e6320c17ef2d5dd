// Case kind `lattice-waves` (cross-check 2): the transducer method on an FCC block of linear
// springs along [100] at low f/f_c (docs/theory.md §7.4 (f), (h); §6.7), every picker's velocity
// against the exact long-wave speeds V_L = a_c sqrt((k_n + k_t)/(2m)) (wave: p) or
// V_T = (a_c/2) sqrt((k_n + k_t)/m) = V_L/√2 (wave: s).
//
// The block (lab/lattice.hpp): cells[0] cubes along x, pre-compressed, held by six walls
// k_wall = wall_stiffness_factor × k_n; one-plane transducers on (100) planes
// `transmitter_plane` and `receiver_plane`, no damping (α = 0).
//
// P: a thin block (a plane P wave needs zero lateral strain: stiff walls, 100 k_n; soft walls let
// the cross-section breathe), lateral surface densities corrected for the plane P wave,
// transducers over the whole cross-section.
//
// S, polarized along y: the frictionless walls normal to z are exact mirrors of a y-polarized
// plane wave (it has no z motion and slips freely along them), so the block is thin along z
// (surface densities corrected for that polarization). The walls normal to y pin the y motion
// of their particles (no pick at all when they bound a thin block); the block is wide along y
// instead, the transmitter spans its width and the receiver only the middle
// 2 × receiver_half_width cubes, so the waves diffracted at the transmitter's ends reach it after
// the first peak. A 40 × 52 × 2 block (16 640 particles) gave +0.47 % (first peak), 36 × 36 × 2
// +1.7 %: the diffracted P wave from ends W cubes aside arrives at √(L² + W²)/V_L, before the S
// first peak at ≈ L/V_T + T/4 unless W ≳ 25 cubes for L = 15 cubes at f/f_c = 0.1.
// The engine has no lateral periodicity, which would make the block exact at any width.
//
//   kind: lattice-waves
//   wave: p                        # p | s
//   cells: [55, 2, 2]
//   radius: 0.5 mm
//   density: 3310 kg/m3
//   normal_stiffness: 1e7          # N/m
//   shear_stiffness: 3e6           # N/m
//   precompression: 1e-4           # overlap / diameter
//   wall_stiffness_factor: 100
//   frequency_ratio: 0.1           # f / f_c, f_c the [100] longitudinal cut-off
//   transmitter_plane: 40          # (100) planes counted from x = 0
//   receiver_plane: 70
//   receiver_half_width: 2         # s only: cubes each side of the middle along y
//   settle_force_ratio: 1e-5
//   slab_planes: 1                 # (100) planes per transducer slab (the random packs' slabs
//                                  # are two diameters thick: 3 planes)
//
// Beside the long-wave errors: vp_dispersion / vs_dispersion, the first-peak velocity over the
// long-wave one less 1 (signed: what the pulse's frequency costs), and for P the cross-spectrum
// phase velocity against the exact dispersion V_ph(f) = ω s / (2 asin(ω/ω_c)) of the chain of
// (100) planes over the measured band (largest relative error), with the two travel distances a
// slab transducer allows: the transmitter's front face to the receiver's centroid
// (phase_velocity_error, what the probes use) and centroid to centroid
// (phase_velocity_error_centroid); and for P the first-peak Vp against the same shot on the exact
// plane chain (analytic/plane_chain.hpp): vp_chain_first_peak_error, vp_dispersion_chain.
#include <fmt/core.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "analytic/lattice.hpp"
#include "analytic/plane_chain.hpp"
#include "lab/lattice.hpp"
#include "results/results_folder.hpp"
#include "verification/case_kinds.hpp"
#include "verification/dynamic_probe.hpp"

namespace grainwave::verification {

namespace {

std::string picker_quantity(signal::Method method, bool shear = false) {
  std::string name(signal::method_name(method));
  for (char& ch : name)
    if (ch == '-') ch = '_';
  return (shear ? "vs_relative_error_" : "vp_relative_error_") + name;
}

// The largest |V_ph,measured × distance_scale / V_ph,exact(f) − 1| over the measured band (NaN
// without a band): the phase velocity is proportional to the travel distance it was computed with.
double phase_velocity_error(const signal::PhaseVelocityCurve& curve,
                            const analytic::Fcc100Waves& exact, double distance_scale) {
  double worst = std::numeric_limits<double>::quiet_NaN();
  for (const signal::PhaseVelocityPoint& p : curve.points) {
    if (!(p.frequency < exact.cutoff_frequency())) continue;
    const double e = std::abs(
        p.phase_velocity * distance_scale / exact.longitudinal_phase_velocity(p.frequency) - 1.0);
    if (!(e <= worst)) worst = e;
  }
  return worst;
}

// The first-peak velocity of the same shot on the exact plane chain (analytic/plane_chain.hpp):
// the engine's Δt, pulse and record length, the slabs' planes (centres within ±(planes − 0.5)
// s/2 of the slab's plane) and the travel distance the probe used.
double chain_first_peak_velocity(const lab::ProbeTrace& trace, const analytic::Fcc100Waves& exact,
                                 int planes, int transmitter, int receiver, int slab_planes,
                                 const DynamicProbeOptions& o) {
  analytic::PlaneChainPulse chain;
  chain.planes = planes + 1;
  chain.plane_stiffness = 2.0 * (exact.normal_stiffness + exact.shear_stiffness);
  chain.particle_mass = exact.particle_mass;
  chain.timestep = trace.dt;
  const int half = (slab_planes - 1) / 2;
  for (int j = -half; j <= half; ++j) {
    chain.transmitter.push_back(transmitter + j);
    chain.receiver.push_back(receiver + j);
  }
  chain.frequency = trace.frequency;
  chain.amplitude = trace.amplitude;
  chain.steps = static_cast<int>(trace.source.size());
  const analytic::PlaneChainTraces t = analytic::plane_chain_pulse(chain);
  signal::TravelTimeOptions options = o.travel_times;
  options.methods = {signal::Method::first_peak};
  options.frequency = trace.frequency;
  return signal::travel_times(t.source, t.receiver, trace.dt, trace.distance, options)
      .at(0)
      .velocity;
}

}  // namespace

CaseKind lattice_waves_case_kind() {
  CaseKind kind;
  kind.name = "lattice-waves";
  kind.summary =
      "P or S wave shot along [100] through an FCC block of linear springs, every picker vs the "
      "exact long-wave velocity (docs/theory.md 7.4 f, h)";
  kind.quantities = {"vp_relative_error",
                     "vs_relative_error",
                     "distance_planes",
                     "wave_strain",
                     "slip_work",
                     "vp_dispersion",
                     "vs_dispersion",
                     "phase_velocity_error",
                     "phase_velocity_error_centroid",
                     "centroid_distance_planes",
                     "vp_dispersion_chain",
                     "vp_chain_first_peak_error"};
  for (signal::Method m : signal::kAllMethods) {
    kind.quantities.push_back(picker_quantity(m));
    kind.quantities.push_back(picker_quantity(m, true));
  }
  kind.expected_seconds = 20.0;
  kind.prepare = [](const ConfigSection& c) -> CaseRun {
    const bool shear = c.choice("wave", {"p", "s"}, "p") == "s";
    std::array<int, 3> cells{55, 2, 2};
    if (c.has("cells")) {
      const std::vector<double> v = c.quantity_list("cells", Dimension::dimensionless);
      if (v.size() != 3) c.fail("cells", "three numbers of cubes, along x, y, z");
      for (int a = 0; a < 3; ++a) {
        if (v[a] < 1 || v[a] > 1000 || v[a] != std::round(v[a]))
          c.fail("cells", "whole numbers of cubes in [1, 1000]");
        cells[a] = static_cast<int>(v[a]);
      }
    }
    lab::LinearLatticeBlock block;
    block.radius = c.quantity("radius", Dimension::length, 0.5e-3, Bounds::positive());
    block.density = c.quantity("density", Dimension::density, 3310.0, Bounds::positive());
    block.normal_stiffness =
        c.quantity("normal_stiffness", Dimension::stiffness, 1e7, Bounds::positive());
    block.shear_stiffness =
        c.quantity("shear_stiffness", Dimension::stiffness, 3e6, Bounds::non_negative());
    block.wall_stiffness_factor =
        c.quantity("wall_stiffness_factor", Dimension::dimensionless, 100.0, Bounds::positive());
    // P: both lateral face pairs corrected; S (y): the mirror faces normal to z only.
    block.polarization = shear ? 1 : 0;
    block.plane_wave_faces = {false, !shear, true};
    const double precompression =
        c.quantity("precompression", Dimension::dimensionless, 1e-4, Bounds{0.0, 0.01, true});
    const double frequency_ratio =
        c.quantity("frequency_ratio", Dimension::dimensionless, 0.1, Bounds{0.0, 0.9, true});
    const int planes = 2 * cells[0];
    const int transmitter = static_cast<int>(c.integer("transmitter_plane", 40, 1, planes - 2));
    const int receiver =
        static_cast<int>(c.integer("receiver_plane", 70, transmitter + 1, planes - 2));
    const double settle_ratio =
        c.quantity("settle_force_ratio", Dimension::dimensionless, 1e-5, Bounds::positive());
    const int slab_planes = static_cast<int>(c.integer("slab_planes", 1, 1, 9));
    const double receiver_half_width =
        shear ? c.quantity("receiver_half_width", Dimension::dimensionless, 2.0,
                           Bounds{0.0, 0.5 * cells[1], true, false})
              : 0.0;
    return [=](const CaseContext& ctx) -> Measurements {
      const double d = 2.0 * block.radius * (1.0 - precompression);
      const lab::Lattice lattice =
          lab::make_lattice({lab::CubicLattice::face_centred_cubic, cells, d});
      dem::Simulation sim = lab::make_linear_lattice_block(lattice, block);
      sim.set_threads(ctx.threads);
      const double r = block.radius;
      const double mass = 4.0 / 3.0 * std::numbers::pi * r * r * r * block.density;
      const analytic::Fcc100Waves exact{block.normal_stiffness, block.shear_stiffness, mass, d};

      const double lo = sim.model().box.lo[0], hi = sim.model().box.hi[0];
      const double s = exact.plane_spacing();
      DynamicProbeOptions o;
      o.probe.axes = {0};
      o.probe.compressional_waves = !shear;
      o.probe.shear_waves = shear;
      o.probe.shear_polarization = 1;
      o.probe.p_frequency = frequency_ratio * exact.cutoff_frequency();
      o.probe.s_frequency = o.probe.p_frequency;
      o.probe.quality_factor = 0.0;  // α = 0
      o.probe.settle_force_ratio = settle_ratio;
      o.probe.settle_max_steps = 40000;
      o.probe.record_factor = 2.5;
      o.probe.transducers.transmitter_position = (transmitter * s - lo) / (hi - lo);
      o.probe.transducers.receiver_position = (receiver * s - lo) / (hi - lo);
      // slab_planes (100) planes: centres within ±(planes − 0.5) s / 2 of the slab centre.
      o.probe.transducers.slab_thickness = (slab_planes - 0.5) * s;
      o.probe.transducers.lateral_margin = 0.05 * lattice.cube_edge;
      if (shear) {
        const double width = sim.model().box.hi[1] - sim.model().box.lo[1];
        o.probe.transducers.receiver_axis_margin[1] =
            0.5 * width - receiver_half_width * lattice.cube_edge;
        o.probe.record_factor = 3.0;
      }
      ctx.report(fmt::format("{} shot at f/f_c = {:.2g}", shear ? "S" : "P", frequency_ratio));
      const DynamicMeasurement m = measure_dynamic(sim, o);
      write_traces(m, ctx.out_dir, "lattice");

      const PulseMeasurement& pulse = m.pulses.at(0);
      const double v0 = shear ? exact.transverse_velocity() : exact.longitudinal_velocity();
      Measurements out{{"distance_planes", pulse.distance / s},
                       {"wave_strain", pulse.wave_strain},
                       {"slip_work", pulse.slip_work}};
      results::StageTable picks(shear
                                    ? std::vector<std::string>{"picker", "Vs_m_s", "Vs_exact_m_s"}
                                    : std::vector<std::string>{"picker", "Vp_m_s", "Vp_exact_m_s"});
      for (signal::Method method : signal::kAllMethods) {
        const auto* pick = pulse.pick(method);
        const double v = pick ? pick->velocity : std::numeric_limits<double>::quiet_NaN();
        out[picker_quantity(method, shear)] = std::abs(v / v0 - 1.0);
        picks.add_row({double(static_cast<int>(method)), v, v0});
      }
      picks.write(ctx.out_dir / "picks.csv");
      out[shear ? "vs_relative_error" : "vp_relative_error"] =
          out[picker_quantity(signal::Method::first_peak, shear)];
      const signal::TravelTime* first = pulse.pick(signal::Method::first_peak);
      out[shear ? "vs_dispersion" : "vp_dispersion"] =
          first ? first->velocity / v0 - 1.0 : std::numeric_limits<double>::quiet_NaN();
      const double centroid = m.probe.traces.at(0).centroid_distance;
      out["centroid_distance_planes"] = centroid / s;
      if (!shear) {
        out["phase_velocity_error"] = phase_velocity_error(pulse.phase, exact, 1.0);
        out["phase_velocity_error_centroid"] =
            phase_velocity_error(pulse.phase, exact, centroid / pulse.distance);
        const double v_chain = chain_first_peak_velocity(m.probe.traces.at(0), exact, planes,
                                                         transmitter, receiver, slab_planes, o);
        out["vp_dispersion_chain"] = v_chain / v0 - 1.0;
        out["vp_chain_first_peak_error"] =
            first ? std::abs(first->velocity / v_chain - 1.0) : std::nan("");
      }
      return out;
    };
  };
  return kind;
}

}  // namespace grainwave::verification
