// Picks on a dispersive signal with a known answer: the 1-D chain of docs/theory.md §7.4 (d)
// (k = m = a = 1: V_0 = 1, f_c = 1/pi), driven at node 0 by the paper's single-cycle sine.
//
// docs/theory.md §7.4 (h): the first-peak pick stays near V_0, above V_phase (not between V_group
// and V_phase), and its table gives 0.977 / 0.992 (f/f_c = 0.3), 0.981 / 0.994 (0.5),
// 0.984 / 0.994 (0.7) at 50 / 200 spacings, with t = t_first peak - 1/(4f); the cross-spectrum
// phase velocity must follow V_phase(f) in band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "signal/pickers.hpp"
#include "signal/spectra.hpp"
#include "signal/travel_times.hpp"
#include "signal/wavelets.hpp"
#include "synthetic.hpp"

using namespace grainwave::signal;
using grainwave::signal::testing::Chain;
using grainwave::signal::testing::propagate_through_chain;
using grainwave::signal::testing::with_noise;

namespace {

struct TableRow {
  double f_over_fc;
  double picked_50;
  double picked_200;
};
constexpr TableRow kChainTable[] = {{0.3, 0.977, 0.992}, {0.5, 0.981, 0.994}, {0.7, 0.984, 0.994}};

struct Shot {
  double f;   // source frequency
  double dt;  // sample interval
  std::vector<double> source, receiver;
};

// The source (node 0 velocity: one sine cycle, then zero) and node `spacings`, propagated
// exactly in the frequency domain; record length spacings / V_0 + tail_periods / f.
Shot exact_shot(double f_over_fc, double spacings, double tail_periods = 200.0) {
  const Chain chain;
  Shot shot;
  shot.f = f_over_fc * chain.f_c();
  shot.dt = 1.0 / (50.0 * shot.f);
  const double record = spacings / chain.v0() + tail_periods / shot.f;
  const std::size_t n = static_cast<std::size_t>(record / shot.dt);
  shot.source = sample({WaveletKind::single_cycle_sine, shot.f, 1, 0.0}, shot.dt, n);
  shot.receiver = propagate_through_chain(shot.source, shot.dt, chain, spacings, 8 * n);
  return shot;
}

// The paper's rule: V = L / (t_first peak - 1/(4f)).
double first_peak_velocity(const Shot& shot, double spacings) {
  return spacings / (first_peak(shot.receiver, shot.dt).time - 0.25 / shot.f);
}

}  // namespace

TEST(SignalChainDispersion, SpectralPhaseVelocityFollowsTheChainDispersion) {
  const Chain chain;
  for (const TableRow& row : kChainTable) {
    for (double spacings : {50.0, 200.0}) {
      const Shot shot = exact_shot(row.f_over_fc, spacings);
      const PhaseVelocityCurve curve =
          phase_velocity(shot.source, shot.receiver, shot.dt, spacings);
      ASSERT_GT(curve.points.size(), 20u);
      // The band holds the source frequency and a factor of more than two about it.
      EXPECT_LT(curve.points.front().frequency, 0.5 * shot.f);
      EXPECT_GT(curve.points.back().frequency, std::min(1.2 * shot.f, 0.75 * chain.f_c()));
      double worst = 0.0, worst_group = 0.0;
      for (const PhaseVelocityPoint& p : curve.points) {
        worst = std::max(worst, std::abs(p.phase_velocity / chain.phase_velocity(p.frequency) - 1));
        if (p.frequency < 0.8 * chain.f_c()) {
          worst_group = std::max(
              worst_group, std::abs(p.group_velocity / chain.group_velocity(p.frequency) - 1));
        }
        EXPECT_GE(p.coherence, 0.9);
      }
      EXPECT_LT(worst, 0.005) << "f/f_c " << row.f_over_fc << ", " << spacings << " spacings";
      EXPECT_LT(worst_group, 0.03) << "f/f_c " << row.f_over_fc << ", " << spacings << " spacings";
    }
  }
}

TEST(SignalChainDispersion, SpectralPhaseVelocityWithNoiseAt40dB) {
  const Chain chain;
  for (const TableRow& row : kChainTable) {
    const Shot shot = exact_shot(row.f_over_fc, 200.0);
    const std::vector<double> noisy = with_noise(shot.receiver, 40.0, 11);
    const PhaseVelocityCurve curve = phase_velocity(shot.source, noisy, shot.dt, 200.0);
    ASSERT_GT(curve.points.size(), 5u);
    // In band, read as where the stated 1-sigma uncertainty is at most 0.1 %.
    double worst = 0.0, worst_sigmas = 0.0;
    std::size_t in_band = 0;
    for (const PhaseVelocityPoint& p : curve.points) {
      const double error = std::abs(p.phase_velocity / chain.phase_velocity(p.frequency) - 1);
      worst_sigmas = std::max(worst_sigmas, error / p.uncertainty);
      if (p.uncertainty > 0.001) continue;
      worst = std::max(worst, error);
      ++in_band;
    }
    EXPECT_GT(in_band, 20u);
    EXPECT_LT(worst, 0.005) << "f/f_c " << row.f_over_fc;
    EXPECT_LT(worst_sigmas, 5.0) << "f/f_c " << row.f_over_fc;  // the uncertainty is honest
  }
}

// A near trace that keeps moving after its pulse, like a released transducer in a lattice: weak
// ringing just below the cut-off (40 tones of seeded phase over 0.85–0.98 f_c, RMS 3 % of the
// pulse's amplitude) follows the cycle, and the far trace is the chain's response to all of it.
// The trace's 99 % energy time is then at the record's end, which trims the whole band off; the
// pulse's duration, given as source_duration, restores the band, which follows the dispersion.
TEST(SignalChainDispersion, SourceDurationForANearTraceThatKeepsMoving) {
  const Chain chain;
  const double spacings = 100.0;
  Shot shot = exact_shot(0.3, spacings);
  const double period = 1.0 / shot.f;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  constexpr int kTones = 40;
  for (int j = 0; j < kTones; ++j) {
    const double f = (0.85 + 0.13 * j / (kTones - 1)) * chain.f_c(), phi = phase(rng);
    for (std::size_t k = 0; k < shot.source.size(); ++k) {
      const double t = (static_cast<double>(k) + 0.5) * shot.dt;
      if (t > period)
        shot.source[k] += 0.03 * std::sqrt(2.0 / kTones) *
                          std::sin(2.0 * std::numbers::pi * f * (t - period) + phi);
    }
  }
  shot.receiver =
      propagate_through_chain(shot.source, shot.dt, chain, spacings, 8 * shot.source.size());
  const std::size_t by_energy =
      phase_velocity(shot.source, shot.receiver, shot.dt, spacings).points.size();
  PhaseVelocityOptions o;
  o.source_duration = period;
  const PhaseVelocityCurve curve = phase_velocity(shot.source, shot.receiver, shot.dt, spacings, o);
  EXPECT_LT(by_energy, 5u);
  ASSERT_GT(curve.points.size(), 20u);
  EXPECT_LT(curve.points.front().frequency, 0.6 * shot.f);
  EXPECT_GT(curve.points.back().frequency, 1.2 * shot.f);
  for (const PhaseVelocityPoint& p : curve.points)
    EXPECT_NEAR(p.phase_velocity / chain.phase_velocity(p.frequency), 1.0, 0.005) << p.frequency;
}

// An interfering burst at the spectrum's peak frequency (in the far trace only: 0.3 of its
// largest amplitude, a Gaussian envelope of 3 periods at 60 % of the record) makes the bins around
// the peak incoherent; the band is then the coherent run that carries the most cross-spectral
// amplitude, beside the burst's, and still follows the dispersion.
TEST(SignalChainDispersion, IncoherentPeakLeavesTheStrongestCoherentRun) {
  const Chain chain;
  const double spacings = 100.0;
  Shot shot = exact_shot(0.3, spacings);
  const auto spectrum = amplitude_spectrum(shot.source, shot.dt);
  std::size_t peak = 1;
  for (std::size_t k = 1; k < spectrum.amplitude.size(); ++k)
    if (spectrum.amplitude[k] > spectrum.amplitude[peak]) peak = k;
  const double burst_f = spectrum.frequency[peak];
  double largest = 0.0;
  for (double v : shot.receiver) largest = std::max(largest, std::abs(v));
  const double centre = 0.6 * shot.dt * double(shot.receiver.size()), width = 3.0 / burst_f;
  for (std::size_t k = 0; k < shot.receiver.size(); ++k) {
    const double t = (double(k) + 0.5) * shot.dt, x = (t - centre) / width;
    shot.receiver[k] +=
        0.3 * largest * std::exp(-x * x) * std::sin(2.0 * std::numbers::pi * burst_f * t);
  }
  const PhaseVelocityCurve curve = phase_velocity(shot.source, shot.receiver, shot.dt, spacings);
  ASSERT_GE(curve.points.size(), 3u);
  const bool below =
      curve.points.back().frequency<burst_f, above = curve.points.front().frequency> burst_f;
  EXPECT_TRUE(below || above) << "the band must not hold the burst's frequency";
  for (const PhaseVelocityPoint& p : curve.points) {
    EXPECT_NEAR(p.phase_velocity / chain.phase_velocity(p.frequency), 1.0, 0.005) << p.frequency;
    EXPECT_GE(p.coherence, 0.9);
  }
}

TEST(SignalChainDispersion, FirstPeakPickStaysNearV0AboveVPhaseAsInTheChainTable) {
  const Chain chain;
  for (const TableRow& row : kChainTable) {
    for (double spacings : {50.0, 200.0}) {
      const Shot shot = exact_shot(row.f_over_fc, spacings, 20.0);
      const double v = first_peak_velocity(shot, spacings);
      const double expected = spacings == 50.0 ? row.picked_50 : row.picked_200;
      // The table's runs release node 0 after the cycle, and its small ringing afterwards moves
      // the peak by up to 0.0025 V_0 at f/f_c = 0.7 (TimeDomainChain below reproduces the table
      // to 3 decimals); here node 0's velocity is exactly one sine cycle.
      EXPECT_NEAR(v, expected, 0.003) << "f/f_c " << row.f_over_fc << ", " << spacings;
      // Above V_phase, not between V_group and V_phase - except at f/f_c = 0.3 over 50
      // spacings, where the table itself (0.977) lies between V_group (0.954) and V_phase
      // (0.985): docs/theory.md's "above V_phase" holds for f/f_c >= 0.5 and at 200 spacings.
      const double v_phase = chain.phase_velocity(shot.f);
      const double v_group = chain.group_velocity(shot.f);
      const bool table_above_phase = expected > v_phase;
      EXPECT_EQ(v > v_phase, table_above_phase) << "f/f_c " << row.f_over_fc << ", " << spacings;
      EXPECT_EQ(v >= v_group && v <= v_phase, !table_above_phase);
      // The same pick through the helper the DEM probe uses (t = peak - source peak).
      TravelTimeOptions only_first_peak;
      only_first_peak.methods = {Method::first_peak};
      const TravelTime t =
          travel_times(shot.source, shot.receiver, shot.dt, spacings, only_first_peak).front();
      EXPECT_NEAR(t.velocity, v, 1e-6 * v);
    }
  }
}

TEST(SignalChainDispersion, TimeDomainChainWithReleasedDriveReproducesTheTable) {
  // Leapfrog on a 400-node chain: node 0's velocity is sin(2 pi f t) for one cycle, then node 0
  // is released (moves under its spring); reflections from the far end arrive after the record.
  const double step = 0.005;
  for (const TableRow& row : kChainTable) {
    const double f = row.f_over_fc / std::numbers::pi;
    const std::size_t nodes = 400;
    std::vector<double> u(nodes, 0.0), v(nodes, 0.0), a(nodes, 0.0);
    std::vector<double> at_50, at_200;
    const int steps = static_cast<int>(270.0 / step);
    for (int n = 0; n < steps; ++n) {
      const double t_half = (n + 0.5) * step;  // velocities live at half steps
      for (std::size_t i = 1; i + 1 < nodes; ++i) a[i] = u[i + 1] - 2 * u[i] + u[i - 1];
      a[0] = u[1] - u[0];
      a[nodes - 1] = u[nodes - 2] - u[nodes - 1];
      for (std::size_t i = 0; i < nodes; ++i) v[i] += a[i] * step;
      if (t_half <= 1.0 / f) v[0] = std::sin(2 * std::numbers::pi * f * t_half);
      for (std::size_t i = 0; i < nodes; ++i) u[i] += v[i] * step;
      at_50.push_back(v[50]);
      at_200.push_back(v[200]);
    }
    // Sample k is at (k + 1/2) step.
    const double v50 = 50.0 / (first_peak(at_50, step).time + 0.5 * step - 0.25 / f);
    const double v200 = 200.0 / (first_peak(at_200, step).time + 0.5 * step - 0.25 / f);
    EXPECT_NEAR(v50, row.picked_50, 0.0006) << "f/f_c " << row.f_over_fc;
    EXPECT_NEAR(v200, row.picked_200, 0.0006) << "f/f_c " << row.f_over_fc;
  }
}

// Each picker's velocity / V_0 on the exactly propagated pulse vs frequency and distance, printed
// for the closing note; every picker must give a pick.
TEST(SignalChainDispersion, PickerBiasVersusFrequencyTable) {
  const Chain chain;
  std::printf(
      "\n1-D chain, single-cycle sine on node 0, exact frequency-domain propagation: "
      "picked velocity / V_0 (spectral: cross-spectrum V_phase at the source "
      "frequency)\n\n| f/f_c | L | V_phase | V_group |");
  for (Method m : kAllMethods) std::printf(" %s |", std::string(method_name(m)).c_str());
  std::printf(" global max | spectral |\n|---|---|---|---|");
  for (std::size_t i = 0; i < std::size(kAllMethods) + 2; ++i) std::printf("---|");
  std::printf("\n");
  for (double ratio : {0.1, 0.2, 0.3, 0.5, 0.7, 0.8}) {
    for (double spacings : {50.0, 200.0}) {
      const Shot shot = exact_shot(ratio, spacings, 60.0);
      std::printf("| %.1f | %.0f | %.4f | %.4f |", ratio, spacings, chain.phase_velocity(shot.f),
                  chain.group_velocity(shot.f));
      for (const TravelTime& t : travel_times(shot.source, shot.receiver, shot.dt, spacings)) {
        EXPECT_TRUE(std::isfinite(t.velocity)) << method_name(t.method) << " at f/f_c " << ratio;
        std::printf(" %.4f |", t.velocity / chain.v0());
      }
      const auto peak = std::max_element(shot.receiver.begin(), shot.receiver.end());
      const double t_max = static_cast<double>(peak - shot.receiver.begin()) * shot.dt;
      std::printf(" %.4f |", spacings / (t_max - 0.25 / shot.f));
      const PhaseVelocityCurve curve =
          phase_velocity(shot.source, shot.receiver, shot.dt, spacings);
      double spectral = std::nan(""), nearest = shot.f;
      for (const PhaseVelocityPoint& p : curve.points) {
        if (std::abs(p.frequency - shot.f) < nearest) {
          nearest = std::abs(p.frequency - shot.f);
          spectral = p.phase_velocity;
        }
      }
      std::printf(" %.4f |\n", spectral / chain.v0());
      if (ratio >= 0.5) {
        EXPECT_GT(first_peak_velocity(shot, spacings), chain.phase_velocity(shot.f));
      }
    }
  }
}
