// Dynamic probes (lab/probe.hpp): transducer selection, the pulse, non-destructiveness
// (Li & Fjær 2012 §3; docs/theory.md §6.2, §6.7, §7.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lab/probe.hpp"
#include "tests/lab/test_probe_specimen.hpp"

namespace {

using namespace grainwave::dem;
using namespace grainwave::lab;

// Spheres of radius 0.5 mm on a simple-cubic lattice of spacing 1 mm, 4 × 4 × 12, linear law,
// pressed together by 1 µm overlaps and held by the walls.
Simulation column() {
  Model m;
  std::vector<Vec3> x;
  const double s = 0.999e-3;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        x.emplace_back(1e-3 * (i + 0.5), 1e-3 * (j + 0.5), 1e-3 * (k + 0.5));
  for (Vec3& p : x) p *= s / 1e-3;
  m.radius.assign(x.size(), 0.5e-3);
  m.density.assign(x.size(), 3310.0);
  m.box.lo = Vec3::Constant(0.5 * s - 0.5e-3 + 0.5e-6);
  m.box.hi = s * Vec3(4, 4, 12) - m.box.lo;
  LawChoice<LinearLaw> law;
  law.params.normal_stiffness = 1e7;
  law.params.shear_stiffness = 3e6;
  law.params.friction_coefficient = 1.0;
  m.pair_law = law;
  return Simulation(std::move(m), x);
}

TEST(Probe, DampingFromQualityFactor) {
  // docs/theory.md §6.2: α = tanh(π / (2Q)); Q = 30 → 0.0523; no damping for Q <= 0 or Q = ∞.
  EXPECT_NEAR(local_damping_for_quality(30.0), std::tanh(std::numbers::pi / 60.0), 1e-15);
  EXPECT_NEAR(local_damping_for_quality(30.0), 0.05231, 1e-5);
  EXPECT_EQ(local_damping_for_quality(0.0), 0.0);
  EXPECT_EQ(local_damping_for_quality(INFINITY), 0.0);
  // Inverse check: Q = π / ln((1 + α)/(1 − α)).
  const double a = local_damping_for_quality(20.0);
  EXPECT_NEAR(std::numbers::pi / std::log((1 + a) / (1 - a)), 20.0, 1e-12);
}

TEST(Probe, TransducersAreSlabsNormalToTheAxisAwayFromTheWalls) {
  Simulation sim = column();
  TransducerOptions o;
  o.axis = 2;
  o.transmitter_position = 0.25;  // z = 3 mm: layer of centres at 2.5 and 3.5 mm? thickness 1 mm
  o.receiver_position = 0.75;     // z = 9 mm
  o.slab_thickness = 1.2e-3;      // centres within ±0.6 mm: the layers at 2.5, 3.5 and 8.5, 9.5
  o.lateral_margin = 0.6e-3;      // drops the outer ring of columns (centres at 0.5 and 3.5 mm)
  const Transducers t = make_transducers(sim, o);
  EXPECT_EQ(t.transmitter.size(), 2u * 4u);  // 2 layers × 2 × 2 inner columns
  EXPECT_EQ(t.receiver.size(), 2u * 4u);
  const double s = 0.999e-3;
  EXPECT_NEAR(t.transmitter_plane, 3 * s, 1e-12);
  EXPECT_NEAR(t.receiver_plane, 9 * s, 1e-12);
  EXPECT_NEAR(t.centroid_distance, 6 * s, 1e-12);
  EXPECT_NEAR(t.front_distance, 5.5 * s, 1e-12);
  EXPECT_EQ(t.distance, t.front_distance);  // the travel distance: from the front face
  for (auto id : t.transmitter) {
    const Vec3 x = sim.position(id);
    EXPECT_GT(x.x(), 0.6e-3);
    EXPECT_LT(x.x(), 3.4e-3);
  }
  // A receiver margin of its own: the receiver spans the whole width along x, the transmitter not.
  TransducerOptions wide = o;
  wide.receiver_axis_margin[0] = 0.0;
  const Transducers w = make_transducers(sim, wide);
  EXPECT_EQ(w.transmitter, t.transmitter);
  EXPECT_EQ(w.receiver.size(), 2u * 4u * 2u);  // 2 layers × 4 columns along x × 2 along y
  // Bad options name what is wrong.
  o.receiver_position = 0.3;
  EXPECT_THROW(make_transducers(sim, o), std::invalid_argument);
  o.receiver_position = 0.99;
  EXPECT_THROW(make_transducers(sim, o), std::invalid_argument);
  o.receiver_position = 0.75;
  o.axis = 3;
  EXPECT_THROW(make_transducers(sim, o), std::invalid_argument);
}

TEST(Probe, PulseIsOneSineCycleWithAtLeastTwentyStepsPerPeriod) {
  Simulation sim = column();
  ProbeOptions o;
  o.axes = {2};
  o.quality_factor = 25.0;
  o.transducers.slab_thickness = 1.2e-3;
  o.transducers.lateral_margin = 0.1e-3;
  o.max_record_steps = 3000;
  const ProbeResult r = probe(sim, o);
  ASSERT_EQ(r.traces.size(), 3u);
  EXPECT_TRUE(r.traces[0].direction.is_p());
  EXPECT_EQ(r.traces[1].direction.polarization, 0);
  EXPECT_EQ(r.traces[2].direction.polarization, 1);
  EXPECT_NEAR(r.local_damping, std::tanh(std::numbers::pi / 50.0), 1e-15);
  const Vec3 size = sim.wall_box().hi - sim.wall_box().lo;
  EXPECT_NEAR(
      r.density,
      3310.0 * 192 * (4.0 / 3.0) * std::numbers::pi * 0.125e-9 / (size[0] * size[1] * size[2]),
      1e-9 * 3310.0);
  for (const ProbeTrace& tr : r.traces) {
    const double period = 1.0 / tr.frequency;
    // Each pulse its own Δt: 20 steps per its own period, capped by the critical step.
    EXPECT_LE(tr.dt, period / 20.0 * (1 + 1e-12));
    EXPECT_EQ(tr.dt, std::min(r.critical_timestep, 1.0 / (tr.frequency * 20)));
    EXPECT_GE(tr.dt, r.timestep);
    // v0 = ε d̄ π f with ε = 1e-5, d̄ = 1 mm.
    EXPECT_NEAR(tr.amplitude, 1e-5 * 1e-3 * std::numbers::pi * tr.frequency, 1e-12);
    double peak = 0.0;
    for (std::size_t k = 0; k < tr.source.size(); ++k) {
      const double t = (k + 0.5) * tr.dt;
      const double expected =
          t < period ? tr.amplitude * std::sin(2 * std::numbers::pi * t / period) : 0.0;
      EXPECT_NEAR(tr.source[k], expected, 1e-15);
      peak = std::max(peak, std::abs(tr.source[k]));
    }
    EXPECT_GE(peak, std::cos(std::numbers::pi / 20) * tr.amplitude * (1 - 1e-12));  // sampled peak
    EXPECT_EQ(tr.source.size(), tr.receiver.size());
    EXPECT_GT(tr.peak_receiver_velocity, 0.0);
  }
  EXPECT_EQ(r.timestep, r.traces[0].dt);  // the shortest: the P pulse's
  EXPECT_EQ(r.traces[0].frequency, 600e3);
  EXPECT_EQ(r.traces[1].frequency, 400e3);
}

// A specimen still moving when the pulse fires (near failure): the silent twin's receiver drift
// is subtracted. On linear springs without damping superposition holds, so the subtracted trace
// of a kicked column equals the quiet column's trace; unsubtracted, the kick spoils the record.
TEST(Probe, BackgroundOfAMovingSpecimenIsSubtracted) {
  ProbeOptions o;
  o.axes = {2};
  o.shear_waves = false;
  o.quality_factor = 0.0;  // Cundall damping is not linear in v: superposition needs α = 0
  o.settle_damping = 0.0;  // keep the kick through the settle
  o.settle_min_steps = 20;
  o.settle_max_steps = 20;
  o.transducers.slab_thickness = 1.2e-3;
  o.transducers.lateral_margin = 0.1e-3;
  o.max_record_steps = 600;
  // Fixed-length records (max_record_steps), so the traces compare sample by sample.
  o.record_factor = 1e9;
  o.min_velocity = 1e-3;
  auto record = [&](bool kick, BackgroundSubtraction mode) {
    Simulation sim = column();
    sim.controls().local_damping = 0.7;  // at rest first: the column starts out of equilibrium
    for (int k = 0; k < 100 && !(k > 0 && sim.unbalanced_force_ratio() < 1e-9); ++k) sim.run(100);
    if (kick)
      for (int id = 0; id < static_cast<int>(sim.size()); ++id)
        if (std::abs(sim.position(id).z() - 9e-3) < 1.6e-3) sim.set_velocity(id, {0, 0, 4e-3});
    ProbeOptions with = o;
    with.subtract_background = mode;
    return probe(sim, with).traces[0];
  };
  const ProbeTrace quiet = record(false, BackgroundSubtraction::never);
  const ProbeTrace kicked = record(true, BackgroundSubtraction::always);
  const ProbeTrace raw = record(true, BackgroundSubtraction::never);
  const ProbeTrace automatic = record(true, BackgroundSubtraction::automatic);
  ASSERT_EQ(quiet.receiver.size(), 600u);
  ASSERT_EQ(kicked.receiver.size(), 600u);
  EXPECT_FALSE(quiet.background_subtracted);
  EXPECT_TRUE(quiet.receiver_background.empty());
  EXPECT_TRUE(kicked.background_subtracted);
  EXPECT_EQ(kicked.receiver_background.size(), 600u);
  EXPECT_TRUE(automatic.background_subtracted);  // the settle missed its force ratio
  double peak = 0.0, subtracted_error = 0.0, raw_error = 0.0, drift = 0.0;
  for (std::size_t k = 0; k < quiet.receiver.size(); ++k) {
    peak = std::max(peak, std::abs(quiet.receiver[k]));
    subtracted_error = std::max(subtracted_error, std::abs(kicked.receiver[k] - quiet.receiver[k]));
    raw_error = std::max(raw_error, std::abs(raw.receiver[k] - quiet.receiver[k]));
    drift = std::max(drift, std::abs(kicked.receiver_background[k]));
    EXPECT_EQ(automatic.receiver[k], kicked.receiver[k]);
  }
  EXPECT_GT(drift, 0.1 * peak);  // the kick is large against the arriving pulse
  EXPECT_GT(raw_error, 0.1 * peak);
  // The wall contacts are Hertzian, not linear: their small non-linearity bounds the agreement
  // (measured 3.6e-5 of the peak, against 0.18 without the twin's transmitter held at rest).
  EXPECT_LT(subtracted_error, 2e-4 * peak);
}

// A stage still ringing when the force ratio is met: the settle goes on until the receiver is
// quiet (drift <= background_fraction of v0), and the silent twin is then not needed; without
// that wait the drift makes the automatic mode run the twin.
TEST(Probe, SettleWaitsForAQuietReceiverInsteadOfRunningTheTwin) {
  ProbeOptions o;
  o.axes = {2};
  o.shear_waves = false;
  o.settle_force_ratio = 1.0;  // met at once: only the receiver's drift keeps the settle going
  o.settle_damping = 0.1;      // light: the kick rings for a few hundred steps
  o.settle_min_steps = 10;
  o.transducers.slab_thickness = 1.2e-3;
  o.transducers.lateral_margin = 0.1e-3;
  o.max_record_steps = 300;
  auto run = [&](int quiet_steps) {
    Simulation sim = column();
    sim.controls().local_damping = 0.7;
    for (int k = 0; k < 100 && !(k > 0 && sim.unbalanced_force_ratio() < 1e-9); ++k) sim.run(100);
    for (int id = 0; id < static_cast<int>(sim.size()); ++id)
      if (std::abs(sim.position(id).z() - 9e-3) < 1.6e-3) sim.set_velocity(id, {0, 0, 4e-3});
    ProbeOptions with = o;
    with.settle_quiet_steps = quiet_steps;
    return probe(sim, with);
  };
  const ProbeResult waited = run(4000);
  const ProbeResult hurried = run(0);
  EXPECT_TRUE(waited.settle_quiet);
  EXPECT_FALSE(waited.traces[0].background_subtracted);
  EXPECT_EQ(waited.silent_twin_steps, 0);
  EXPECT_GT(waited.settle_steps, hurried.settle_steps);
  EXPECT_EQ(hurried.settle_steps, o.settle_min_steps);
  EXPECT_FALSE(hurried.settle_quiet);
  EXPECT_TRUE(hurried.traces[0].background_subtracted);
  EXPECT_EQ(hurried.silent_twin_steps, static_cast<int>(hurried.traces[0].receiver.size()));
}

// Both S pulses of an axis hold the twin's transmitter equally long: one twin serves both (its
// record is as long as the longer of the two), and the pulsed traces are those without a twin.
TEST(Probe, BothShearPulsesShareOneSilentTwin) {
  ProbeOptions o;
  o.axes = {2};
  o.compressional_waves = false;
  o.transducers.slab_thickness = 1.2e-3;
  o.transducers.lateral_margin = 0.1e-3;
  o.max_record_steps = 400;
  Simulation sim = column();
  o.subtract_background = BackgroundSubtraction::always;
  const ProbeResult with = probe(sim, o);
  o.subtract_background = BackgroundSubtraction::never;
  const ProbeResult without = probe(sim, o);
  ASSERT_EQ(with.traces.size(), 2u);
  EXPECT_FALSE(with.traces[0].direction.is_p());
  const std::size_t longer =
      std::max(with.traces[0].receiver.size(), with.traces[1].receiver.size());
  EXPECT_EQ(with.silent_twin_steps, static_cast<int>(longer));
  for (int p = 0; p < 2; ++p) {
    const ProbeTrace &a = with.traces[p], &b = without.traces[p];
    ASSERT_EQ(a.receiver_background.size(), a.receiver.size());
    double peak = 0.0;
    for (double v : b.receiver) peak = std::max(peak, std::abs(v));
    const std::size_t n = std::min(a.receiver.size(), b.receiver.size());
    for (std::size_t k = 0; k < n; ++k)
      EXPECT_NEAR(a.receiver[k] + a.receiver_background[k], b.receiver[k], 1e-12 * peak);
  }
}

TEST(Probe, BadOptionsAreRejected) {
  Simulation sim = column();
  ProbeOptions o;
  o.steps_per_period = 10;
  EXPECT_THROW(probe(sim, o), std::invalid_argument);
  o = {};
  o.axes = {};
  EXPECT_THROW(probe(sim, o), std::invalid_argument);
  o = {};
  o.strain_amplitude = 0.0;
  EXPECT_THROW(probe(sim, o), std::invalid_argument);
  o = {};
  o.compressional_waves = false;
  o.shear_waves = false;
  EXPECT_THROW(probe(sim, o), std::invalid_argument);
}

TEST(Probe, LeavesNoTraceAndTheLoadingPathIsUnchanged) {
  // Two identical specimens under servo loading; one is probed (all three axes, plasticity
  // frozen, then the tangent check) between two loading legs. The states must be bitwise equal.
  Simulation a = probe_testing::bonded_specimen(5, 5, 8, 200, 1e6, 300);
  Simulation b = probe_testing::bonded_specimen(5, 5, 8, 200, 1e6, 300);
  ASSERT_EQ(a.state_hash(), b.state_hash());
  const auto model_hash = a.model().hash();
  const auto before = a.state_hash();
  ProbeOptions o;
  o.axes = {0, 1, 2};
  o.settle_max_steps = 200;
  o.max_record_steps = 400;
  const ProbeResult r = probe(a, o);
  EXPECT_TRUE(r.plasticity_frozen);
  EXPECT_EQ(r.traces.size(), 9u);
  EXPECT_EQ(a.state_hash(), before);
  EXPECT_EQ(a.model().hash(), model_hash);  // freeze_plasticity set back
  TangentOptions t;
  t.relax_max_steps = 300;
  elastic_tangent(a, t);
  EXPECT_EQ(a.state_hash(), before);
  a.run(100);
  b.run(100);
  EXPECT_EQ(a.state_hash(), b.state_hash());
}

}  // namespace
