// Transducer method on an FCC lattice of linear springs (docs/theory.md §7.4 (f), (h); §6.7):
// picked P and S velocities along [100] against the exact long-wave speeds at low f/f_c; at higher
// f/f_c the spectral phase velocity against the exact longitudinal V_phase(f) and the first-peak
// pick against a reference signal made with the same source and pick rule (exact propagation of the
// recorded source through the lattice dispersion by FFT), not the group/phase bracket.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "analytic/lattice.hpp"
#include "common/nan.hpp"
#include "lab/lattice.hpp"
#include "lab/probe.hpp"
#include "signal/fft.hpp"
#include "signal/pickers.hpp"
#include "verification/dynamic_probe.hpp"

namespace {

using grainwave::dem::Simulation;
using grainwave::dem::Vec3;
namespace gv = grainwave::verification;
namespace gs = grainwave::signal;
namespace ga = grainwave::analytic;
constexpr double kPi = std::numbers::pi;
using grainwave::kNaN;

// The example lattice of docs/theory.md §7.4 (f): k_n = 1e7 N/m, k_t = 3e6 N/m, R = 0.5 mm,
// ρ_s = 3310 kg/m³, pre-compressed by an overlap of 1e-4 of the diameter and held by six
// frictionless linear walls (lab/lattice.hpp); exact speeds from analytic/lattice.hpp.
struct FccLattice {
  double radius = 0.5e-3;
  double density = 3310.0;
  double kn = 1e7;
  double kt = 3e6;
  double wall_stiffness_factor = 1.0;  // k_wall / k_n
  double mass() const { return 4.0 / 3.0 * kPi * radius * radius * radius * density; }
  double neighbour_distance() const { return 2.0 * radius * (1.0 - 1e-4); }
  ga::Fcc100Waves waves() const { return {kn, kt, mass(), neighbour_distance()}; }
  double cube() const { return std::sqrt(2.0) * neighbour_distance(); }
  double plane_spacing() const { return waves().plane_spacing(); }
  double omega_c() const { return waves().cutoff_angular_frequency(); }
  double f_c() const { return waves().cutoff_frequency(); }
  double v_longitudinal() const { return waves().longitudinal_velocity(); }
  double v_transverse() const { return waves().transverse_velocity(); }
  double v_phase_longitudinal(double f) const { return waves().longitudinal_phase_velocity(f); }
  double v_group_longitudinal(double f) const { return waves().longitudinal_group_velocity(f); }

  // nx × ny × nz cubes; lateral surfaces marked in `corrected` get the plane-wave density
  // correction for waves along x polarized along `polarization`.
  Simulation build(int nx, int ny, int nz, int polarization, std::array<bool, 3> corrected) const {
    const grainwave::lab::Lattice lattice = grainwave::lab::make_lattice(
        {grainwave::lab::CubicLattice::face_centred_cubic, {nx, ny, nz}, neighbour_distance()});
    grainwave::lab::LinearLatticeBlock block;
    block.radius = radius;
    block.density = density;
    block.normal_stiffness = kn;
    block.shear_stiffness = kt;
    block.wall_stiffness_factor = wall_stiffness_factor;
    block.propagation_axis = 0;
    block.polarization = polarization;
    block.plane_wave_faces = corrected;
    return grainwave::lab::make_linear_lattice_block(lattice, block);
  }
};

// First-peak velocity of a reference receiver signal: the recorded source propagated n planes
// through the exact [100] longitudinal dispersion of the leapfrog-integrated lattice,
// (2/Δt) sin(ωΔt/2) = ω_c sin(q s / 2), by FFT (evanescent above the cut-off).
double reference_first_peak_velocity(const FccLattice& lat, const std::vector<double>& source,
                                     double dt, double distance) {
  const double planes = distance / lat.plane_spacing();
  const std::size_t n = gs::next_fast_size(8 * source.size());
  gs::RealFft fft(n);
  std::vector<std::complex<double>> spectrum = fft.forward(source);
  for (std::size_t k = 0; k < spectrum.size(); ++k) {
    const double w = 2.0 * kPi * double(k) / (double(n) * dt);
    const double x = 2.0 / (lat.omega_c() * dt) * std::sin(0.5 * w * dt);
    std::complex<double> h;
    if (x < 1.0)
      h = std::exp(std::complex<double>(0.0, -2.0 * std::asin(x) * planes));
    else
      h = std::pow(-1.0, std::round(planes)) * std::exp(-2.0 * std::acosh(x) * planes);
    spectrum[k] *= h;
  }
  std::vector<double> receiver = fft.inverse(spectrum);
  receiver.resize(source.size());
  const auto rx = gs::first_peak(receiver, dt);
  const auto sx = gs::first_peak(source, dt);
  return distance / (rx.time - sx.time);
}

// A block of nx × ny × nz cubes with one-plane transducers on (100) planes `first` and
// `first + planes` (counted from x = 0), lateral margin in cubes.
struct Geometry {
  int nx, ny, nz;
  int first_plane;
  int planes;
  double margin_cubes;
};

}  // namespace

// The P lattice: 55 × 2 × 2 cubes along x (110 planes), lateral faces density-corrected, walls
// 100 × k_n stiff (a plane P wave needs zero lateral strain; soft wall contacts would let the
// cross-section breathe), one-plane transducers on planes 40 and 70 over the whole cross-section
// (the end walls are 40 planes away, so no reflection reaches the receiver within the record),
// settled to a force ratio of 1e-7 so the residual motion is ~1e-5 of the pulse (the spectral
// phase velocity needs it: at 1e-5 its deviations grow to 2.5-3.7 %).
struct PLattice {
  FccLattice lat;
  Geometry g{55, 2, 2, 40, 30, 0.05};
  Simulation sim;
  PLattice() : lat(stiff_walls()), sim(lat.build(g.nx, g.ny, g.nz, 0, {false, true, true})) {
    sim.set_threads(2);
    // Settle once (the probe's own settling then ends at its minimum step count).
    sim.controls().local_damping = 0.7;
    for (int k = 0; k < 800 && !(k > 0 && sim.unbalanced_force_ratio() < 1e-7); ++k) sim.run(50);
    sim.controls().local_damping = 0.0;
  }
  // Probes are non-destructive: one settled lattice serves every test.
  static PLattice& shared() {
    static PLattice lattice;
    return lattice;
  }
  static FccLattice stiff_walls() {
    FccLattice l;
    l.wall_stiffness_factor = 100.0;
    return l;
  }
  gv::DynamicMeasurement shoot_p(double f_ratio) {
    const double lo = sim.model().box.lo[0], hi = sim.model().box.hi[0];
    const double s = lat.plane_spacing();
    gv::DynamicProbeOptions o;
    o.probe.axes = {0};
    o.probe.shear_waves = false;
    o.probe.p_frequency = f_ratio * lat.f_c();
    o.probe.quality_factor = 0.0;  // α = 0
    o.probe.settle_force_ratio = 1e-7;
    o.probe.settle_max_steps = 20000;
    o.probe.record_factor = 2.5;
    o.probe.transducers.transmitter_position = (g.first_plane * s - lo) / (hi - lo);
    o.probe.transducers.receiver_position = ((g.first_plane + g.planes) * s - lo) / (hi - lo);
    o.probe.transducers.slab_thickness = 0.5 * s;
    o.probe.transducers.lateral_margin = g.margin_cubes * lat.cube();
    return gv::measure_dynamic(sim, o);
  }
};

void print_row(double f_ratio, const gv::PulseMeasurement& p, double exact, double reference) {
  for (const auto& t : p.picks)
    std::printf("| %.2f | %-17s | %8.1f | %8.1f | %+6.2f %% | ref %8.1f |\n", f_ratio,
                std::string(gs::method_name(t.method)).c_str(), t.velocity, exact,
                100.0 * (t.velocity / exact - 1.0), reference);
}

TEST(DynamicProbeLattice, LongWavePVelocityWithinOnePercent) {
  PLattice& p = PLattice::shared();
  const auto m = p.shoot_p(0.1);
  ASSERT_EQ(m.pulses.size(), 1u);
  const auto& pulse = m.pulses[0];
  EXPECT_NEAR(pulse.distance, 30 * p.lat.plane_spacing(), 1e-3 * p.lat.plane_spacing());
  const double exact = p.lat.v_longitudinal();
  print_row(0.1, pulse, exact, kNaN);
  const auto* first = pulse.pick(gs::Method::first_peak);
  ASSERT_NE(first, nullptr);
  EXPECT_NEAR(first->velocity / exact, 1.0, 0.01);
  const auto* threshold = pulse.pick(gs::Method::threshold);
  ASSERT_NE(threshold, nullptr);
  EXPECT_NEAR(threshold->velocity / exact, 1.0, 0.01);
  // The dynamic phase: α = 0, true masses, ≥ 20 steps per period.
  EXPECT_EQ(m.probe.local_damping, 0.0);
  EXPECT_LE(m.probe.timestep, 1.0 / (0.1 * p.lat.f_c() * 20));
}

// The S wave along [100], polarized along y (C44: V_T = (a_c/2) sqrt((k_n + k_t)/m) = V_L/√2).
// The frictionless walls normal to z are mirrors of a y-polarized plane wave, so 2 cubes along z
// suffice (surface densities corrected for that polarization); the walls normal to y pin the
// y motion, so the block is 52 cubes wide along y, the transmitter spans the width and the
// receiver only the middle 4 cubes: the waves diffracted at the transmitter's ends then arrive
// after the first peak (36 cubes wide: +1.7 %). Transducers on planes 24 and 54 (the end walls
// 12 and 13 cubes away), k_wall = k_n.
TEST(DynamicProbeLattice, LongWaveSVelocityWithinOnePercent) {
  FccLattice lat;
  lat.wall_stiffness_factor = 1.0;
  const Geometry g{40, 52, 2, 24, 30, 0.05};
  Simulation sim = lat.build(g.nx, g.ny, g.nz, 1, {false, false, true});
  sim.set_threads(2);
  const double lo = sim.model().box.lo[0], hi = sim.model().box.hi[0];
  const double s = lat.plane_spacing();
  gv::DynamicProbeOptions o;
  o.probe.axes = {0};
  o.probe.compressional_waves = false;
  o.probe.shear_polarization = 1;
  o.probe.s_frequency = 0.1 * lat.f_c();
  o.probe.quality_factor = 0.0;  // α = 0
  o.probe.settle_force_ratio = 1e-5;
  o.probe.settle_max_steps = 20000;
  o.probe.transducers.transmitter_position = (g.first_plane * s - lo) / (hi - lo);
  o.probe.transducers.receiver_position = ((g.first_plane + g.planes) * s - lo) / (hi - lo);
  o.probe.transducers.slab_thickness = 0.5 * s;  // one (100) plane
  o.probe.transducers.lateral_margin = g.margin_cubes * lat.cube();
  const double width = sim.model().box.hi[1] - sim.model().box.lo[1];
  o.probe.transducers.receiver_axis_margin[1] = 0.5 * width - 2.0 * lat.cube();
  const auto m = gv::measure_dynamic(sim, o);
  ASSERT_EQ(m.pulses.size(), 1u);
  const auto& pulse = m.pulses[0];
  EXPECT_EQ(pulse.direction.polarization, 1);
  EXPECT_NEAR(pulse.distance, 30 * s, 1e-3 * s);
  // The receiver is the middle of the transmitter's width.
  EXPECT_LT(m.probe.transducers[0].receiver.size(), m.probe.transducers[0].transmitter.size() / 5);
  const double exact = lat.v_transverse();
  EXPECT_NEAR(exact, lat.v_longitudinal() / std::sqrt(2.0), 1e-9 * exact);
  print_row(0.1, pulse, exact, kNaN);
  const auto* first = pulse.pick(gs::Method::first_peak);
  ASSERT_NE(first, nullptr);
  EXPECT_NEAR(first->velocity / exact, 1.0, 0.01);
  EXPECT_EQ(m.probe.traces[0].slip_work, 0.0);
}

// docs/theory.md §7.4 (h): in the dispersive regime the first-peak pick is compared with a
// reference made with the same source and the same pick rule (the recorded source propagated
// through the exact dispersion of the leapfrog lattice), not with the group/phase bracket.
// Measured: −0.09 % at f/f_c = 0.3, +0.22 % at 0.5.
TEST(DynamicProbeLattice, DispersiveFirstPeakMatchesTheSameRuleReference) {
  PLattice& p = PLattice::shared();
  for (double f_ratio : {0.3, 0.5}) {
    const auto m = p.shoot_p(f_ratio);
    const auto& pulse = m.pulses[0];
    const auto& tr = m.probe.traces[0];
    const double reference = reference_first_peak_velocity(p.lat, tr.source, tr.dt, tr.distance);
    print_row(f_ratio, pulse, p.lat.v_longitudinal(), reference);
    const auto* first = pulse.pick(gs::Method::first_peak);
    ASSERT_NE(first, nullptr);
    EXPECT_NEAR(first->velocity / reference, 1.0, 0.005) << "f/f_c = " << f_ratio;
  }
}

// The spectral phase velocity (transmitter's actual motion against the receiver's,
// verification/dynamic_probe.cpp) against the exact V_phase(f) of the lattice up to 0.35 f_c,
// where V_phase is 2 % below the long-wave speed. Measured: within 1.27 % (0.3 f_c pulse) and
// 1.24 % (0.5 f_c pulse) over 0.11–0.35 f_c. The residual is the block's, not the estimator's: the
// cross-spectral phase of the recorded source propagated exactly through the lattice dispersion,
// cut at the record's end, is within 0.12 % of V_phase there; the DEM block falls below V_phase by
// 0.3 % at 0.1 f_c growing to 1.3 % at 0.34 f_c on this 2 × 2-cube cross-section and by half that
// on a 4 × 4 one (the lateral-face spheres lack neighbours: they rotate and press on the walls). At
// the top of the band the curve is closer to V_phase than to the long-wave speed: it follows the
// dispersion.
TEST(DynamicProbeLattice, SpectralPhaseVelocityFollowsVPhase) {
  PLattice& p = PLattice::shared();
  for (double f_ratio : {0.3, 0.5}) {
    const auto m = p.shoot_p(f_ratio);
    const auto& pulse = m.pulses[0];
    int compared = 0;
    double worst = 0.0;
    const gs::PhaseVelocityPoint* top = nullptr;
    for (const auto& q : pulse.phase.points) {
      if (q.frequency > 0.35 * p.lat.f_c()) continue;
      const double exact = p.lat.v_phase_longitudinal(q.frequency);
      EXPECT_NEAR(q.phase_velocity / exact, 1.0, 0.015) << "f = " << q.frequency;
      worst = std::max(worst, std::abs(q.phase_velocity / exact - 1.0));
      ++compared;
      top = &q;
    }
    ASSERT_NE(top, nullptr);
    EXPECT_GE(top->frequency, 0.3 * p.lat.f_c());
    EXPECT_LT(std::abs(top->phase_velocity / p.lat.v_phase_longitudinal(top->frequency) - 1.0),
              std::abs(top->phase_velocity / p.lat.v_longitudinal() - 1.0));
    std::printf("  f/f_c %.2f: spectral phase velocity, largest deviation from V_phase %.2f %%\n",
                f_ratio, 100.0 * worst);
    EXPECT_GE(compared, 3);
  }
}
