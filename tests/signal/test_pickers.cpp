// Pickers on synthetic traces with known answers: a delayed copy of each wavelet, with seeded
// white noise at stated SNRs (SNR = 20 log10(peak / noise RMS), noise on the receiver only, the
// source being the clean drive signal, as in the DEM and in a lab's trigger channel). Sampling:
// 500 kHz wavelets at dt = 0.1 us, 20 samples per period (the DEM probe's ~24, docs/theory.md
// §7.1).
//
// What "accuracy" can mean here: the Cramer-Rao bound for a delay estimated from the whole
// waveform with white noise on one trace is sigma_tau = sigma / sqrt(sum xdot^2); for the
// single-cycle sine at 20 samples per period and 40 dB that is 1.0 % of a sample. Only the
// cross-correlation (a matched filter) reaches it; pickers that use a few samples around one
// feature (a peak, a crossing) scatter 10-50x more at the same SNR. The tests assert each
// method's bias without noise and its scatter at 40 dB against bounds measured here and printed
// by DelayAccuracyTable.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "signal/pickers.hpp"
#include "signal/travel_times.hpp"
#include "signal/wavelets.hpp"
#include "synthetic.hpp"

using namespace grainwave::signal;
using grainwave::signal::testing::with_noise;

namespace {

constexpr double kFrequency = 500e3;
constexpr double kDt = 1e-7;
constexpr std::size_t kSamples = 1024;
constexpr double kNoiseFree = std::numeric_limits<double>::infinity();
constexpr int kTrials = 100;

struct WaveletCase {
  WaveletKind kind;
  const char* name;
};
constexpr WaveletCase kWavelets[] = {{WaveletKind::single_cycle_sine, "single-cycle sine"},
                                     {WaveletKind::hann_tone_burst, "Hann burst (3 cycles)"},
                                     {WaveletKind::ricker, "Ricker"}};

Wavelet source_wavelet(WaveletKind kind) {
  return {kind, kFrequency, 3, 5e-6};
}

struct Stats {
  double mean = 0.0;     // error, in samples
  double rms = 0.0;      // error, in samples
  double worst = 0.0;    // largest |error|, in samples
  double quality = 0.0;  // mean quality figure
  int missed = 0;        // trials without a pick
};

// Error of `method` on the receiver = source delayed by delay_samples (+ noise), over trials.
Stats delay_error(WaveletKind kind, Method method, double snr_db,
                  const std::vector<double>& delays_in_samples, int trials) {
  const Wavelet source_w = source_wavelet(kind);
  const std::vector<double> source = sample(source_w, kDt, kSamples);
  Stats s;
  int count = 0;
  for (double delay : delays_in_samples) {
    Wavelet receiver_w = source_w;
    receiver_w.onset += delay * kDt;
    const std::vector<double> clean = sample(receiver_w, kDt, kSamples);
    for (int trial = 0; trial < trials; ++trial) {
      const std::vector<double> receiver =
          std::isinf(snr_db) ? clean : with_noise(clean, snr_db, 7919u * trial + 17u);
      TravelTimeOptions options;
      options.methods = {method};
      const TravelTime t = travel_times(source, receiver, kDt, 0.0, options).front();
      if (std::isnan(t.travel_time)) {
        ++s.missed;
        continue;
      }
      const double error = t.travel_time / kDt - delay;
      s.mean += error;
      s.rms += error * error;
      s.worst = std::max(s.worst, std::abs(error));
      s.quality += t.quality;
      ++count;
    }
  }
  if (count > 0) {
    s.mean /= count;
    s.rms = std::sqrt(s.rms / count);
    s.quality /= count;
  }
  return s;
}

const std::vector<double> kFractionalDelays{37.0, 37.25, 37.3, 37.5, 37.75};

Stats noise_free(WaveletKind kind, Method method) {
  return delay_error(kind, method, kNoiseFree, kFractionalDelays, 1);
}
Stats noisy(WaveletKind kind, Method method, double snr_db, int trials = kTrials) {
  return delay_error(kind, method, snr_db, {37.3}, trials);
}

}  // namespace

// The table of the closing note: each method's error in % of a sample period.
TEST(SignalPickers, DelayAccuracyTable) {
  std::printf(
      "\nDelay of a copy of each wavelet, error in %% of the sample period dt "
      "(20 samples/period; noise-free: worst over delays 37.0/37.25/37.3/37.5/37.75 dt; "
      "noisy: delay 37.3 dt, %d seeds, mean / RMS; q = mean quality)\n\n",
      kTrials);
  std::printf(
      "| wavelet | method | noise-free | 60 dB mean / RMS (q) | 40 dB mean / RMS (q) | "
      "20 dB mean / RMS (q) [missed] |\n|---|---|---|---|---|---|\n");
  for (const WaveletCase& w : kWavelets) {
    for (Method m : kAllMethods) {
      const Stats clean = noise_free(w.kind, m);
      std::printf("| %s | %s | %.2f |", w.name, std::string(method_name(m)).c_str(),
                  100 * clean.worst);
      for (double snr : {60.0, 40.0, 20.0}) {
        const Stats s = noisy(w.kind, m, snr);
        std::printf(" %+.2f / %.2f (%.4f)", 100 * s.mean, 100 * s.rms, s.quality);
        if (s.missed) std::printf(" [%d]", s.missed);
        std::printf(" |");
        if (snr > 30) {
          EXPECT_EQ(s.missed, 0) << w.name << " " << method_name(m) << " at " << snr;
        }
      }
      std::printf("\n");
    }
  }
}

namespace {

// Bounds in % of dt: the worst noise-free error over fractional delays, and the RMS error at
// 40 dB, per wavelet in the order of kWavelets and per method in the order of kAllMethods
// (first-peak, threshold, aic, sta-lta, cross-correlation, envelope-peak). About 1.5x the
// values DelayAccuracyTable measures; cross-correlation is held to the 1 % (noise-free)
// and to 1.5 % at 40 dB, just above the Cramer-Rao bound of ~1 %. The 3-cycle burst's first
// peak, with the default 20 % minimum fraction, is the carrier peak before the centre (0.29 of
// the maximum), on the rising Hann slope: noisier than the centre peak.
constexpr double kNoiseFreeBound[3][6] = {{1, 20, 80, 25, 1, 15},  // single-cycle sine
                                          {3, 1, 80, 10, 1, 1},    // Hann burst
                                          {5, 4, 100, 8, 1, 1}};   // Ricker
constexpr double k40dBRmsBound[3][6] = {
    {17, 20, 40, 30, 1.5, 80}, {33, 42, 800, 35, 1.5, 130}, {24, 65, 2100, 45, 1.5, 55}};

}  // namespace

TEST(SignalPickers, EveryMethodRecoversAFractionalDelayWithoutNoise) {
  for (std::size_t w = 0; w < 3; ++w) {
    for (std::size_t m = 0; m < 6; ++m) {
      const Stats s = noise_free(kWavelets[w].kind, kAllMethods[m]);
      EXPECT_EQ(s.missed, 0);
      EXPECT_LT(100 * s.worst, kNoiseFreeBound[w][m])
          << kWavelets[w].name << ", " << method_name(kAllMethods[m]);
    }
  }
}

TEST(SignalPickers, CrossCorrelationDelayIsWithinOnePercentOfASampleAt40dB) {
  for (const WaveletCase& w : kWavelets) {
    const Stats clean = noise_free(w.kind, Method::cross_correlation);
    EXPECT_LT(clean.worst, 0.01) << w.name;
    const Stats s40 = noisy(w.kind, Method::cross_correlation, 40.0);
    EXPECT_LT(std::abs(s40.mean), 0.01) << w.name;
    EXPECT_LT(s40.rms, 0.015) << w.name;
    const Stats s60 = noisy(w.kind, Method::cross_correlation, 60.0);
    EXPECT_LT(s60.rms, 0.01) << w.name;
  }
}

TEST(SignalPickers, ScatterAt40dBStaysWithinMeasuredBoundsAndPeakPicksAreUnbiased) {
  for (std::size_t w = 0; w < 3; ++w) {
    for (std::size_t m = 0; m < 6; ++m) {
      const Method method = kAllMethods[m];
      const Stats s = noisy(kWavelets[w].kind, method, 40.0);
      EXPECT_LT(100 * s.rms, k40dBRmsBound[w][m])
          << kWavelets[w].name << ", " << method_name(method);
      if (method == Method::first_peak || method == Method::envelope_peak) {
        // No bias beyond the noise-free one and the statistical error of the mean.
        const double allowed = kNoiseFreeBound[w][m] / 100 + 3 * s.rms / std::sqrt(kTrials);
        EXPECT_LT(std::abs(s.mean), allowed) << kWavelets[w].name << ", " << method_name(method);
      }
    }
  }
}

TEST(SignalPickers, QualityFallsAsNoiseGrows) {
  for (const WaveletCase& w : kWavelets) {
    for (Method m : kAllMethods) {
      const double q_clean = noise_free(w.kind, m).quality;
      const double q60 = noisy(w.kind, m, 60.0, 20).quality;
      const double q40 = noisy(w.kind, m, 40.0, 20).quality;
      const double q20 = noisy(w.kind, m, 20.0, 20).quality;
      // (STA/LTA's LTA floor, at -40 dB, hides noise below it: equal there.)
      EXPECT_GE(q_clean + 1e-12, q60) << w.name << ", " << method_name(m);
      EXPECT_GT(q60, q40) << w.name << ", " << method_name(m);
      EXPECT_GT(q40, q20) << w.name << ", " << method_name(m);
      EXPECT_GT(q20, 0.0) << w.name << ", " << method_name(m);
    }
  }
}

// Absolute pick times on a clean single-cycle sine starting at 5 us (500 kHz, dt = 0.1 us).
TEST(SignalPickers, PickTimesOnTheSingleCycleSine) {
  const Wavelet w = source_wavelet(WaveletKind::single_cycle_sine);
  const std::vector<double> x = sample(w, kDt, kSamples);
  // The paper's pick: onset + 1/(4f), to the parabola's accuracy.
  const Pick peak = first_peak(x, kDt);
  EXPECT_NEAR(peak.time, peak_time(w), 0.01 * kDt);
  EXPECT_DOUBLE_EQ(peak.quality, 1.0);
  // 10 % of the peak is crossed asin(0.1) / (2 pi f) after the onset.
  EXPECT_NEAR(threshold_onset(x, kDt).time, w.onset + std::asin(0.1) / (2 * M_PI * kFrequency),
              0.2 * kDt);
  // AIC and STA/LTA: at the onset to a sample, and triggered within the first quarter period.
  EXPECT_NEAR(aic_onset(x, kDt).time, w.onset, kDt);
  const Pick trigger = sta_lta_trigger(x, kDt);
  EXPECT_GE(trigger.time, w.onset);
  EXPECT_LE(trigger.time, w.onset + 0.25 / kFrequency);
  // The source fires 5 us in and the receiver 37.3 samples later.
  EXPECT_DOUBLE_EQ(first_motion_polarity(x), 1);
}

TEST(SignalPickers, NegativePolarityPicksTroughs) {
  Wavelet w = source_wavelet(WaveletKind::single_cycle_sine);
  std::vector<double> x = sample(w, kDt, kSamples);
  for (double& v : x) v = -v;
  EXPECT_EQ(first_motion_polarity(x), -1);
  PickOptions options;
  options.polarity = -1;
  EXPECT_NEAR(first_peak(x, kDt, options).time, peak_time(w), 0.01 * kDt);
  // With the default polarity the first (positive) peak is the second half-cycle.
  EXPECT_NEAR(first_peak(x, kDt).time, w.onset + 0.75 / kFrequency, 0.01 * kDt);
}

TEST(SignalPickers, FirstPeakSkipsAPrecursorBelowTheMinimumFraction) {
  // A 0.15-amplitude precursor, then the main arrival: the first peak is the main one.
  Wavelet precursor = source_wavelet(WaveletKind::single_cycle_sine);
  Wavelet main = precursor;
  main.onset += 20e-6;
  std::vector<double> x = sample(main, kDt, kSamples);
  const std::vector<double> early = sample(precursor, kDt, kSamples);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.15 * early[i];
  EXPECT_NEAR(first_peak(x, kDt).time, peak_time(main), 0.01 * kDt);
  PickOptions low;
  low.peak_min_fraction = 0.1;
  EXPECT_NEAR(first_peak(x, kDt, low).time, peak_time(precursor), 0.01 * kDt);
}

TEST(SignalPickers, NothingToPickGivesNoPick) {
  const std::vector<double> silent(256, 0.0);
  for (Method m : kAllMethods) {
    const TravelTime t = travel_times(silent, silent, kDt, 0.01, {{m}, {}, true}).front();
    EXPECT_TRUE(std::isnan(t.travel_time)) << method_name(m);
    EXPECT_EQ(t.quality, 0.0);
    EXPECT_TRUE(std::isnan(t.velocity));
  }
  EXPECT_FALSE(first_peak(std::vector<double>{1.0, 2.0}, kDt).found());
  EXPECT_THROW(first_peak(silent, 0.0), std::invalid_argument);
}

TEST(SignalPickers, CrossCorrelationFindsNegativeDelaysWhenAllowed) {
  const Wavelet w = source_wavelet(WaveletKind::ricker);
  Wavelet later = w;
  later.onset += 12.4 * kDt;
  const std::vector<double> a = sample(w, kDt, 512), b = sample(later, kDt, 512);
  PickOptions both_ways;
  both_ways.nonnegative_delay = false;
  EXPECT_NEAR(cross_correlation_delay(b, a, kDt, both_ways).time, -12.4 * kDt, 0.01 * kDt);
  EXPECT_NEAR(cross_correlation_delay(a, b, kDt, both_ways).time, 12.4 * kDt, 0.01 * kDt);
  EXPECT_NEAR(cross_correlation_delay(a, b, kDt).quality, 1.0, 1e-6);
}

// The helper the DEM probe calls: every method, travel time and velocity, in one call.
TEST(SignalTravelTimes, EveryMethodGivesTravelTimeAndVelocity) {
  const double distance = 0.02;  // 20 mm at 2500 m/s: 8 us = 80 samples
  const Wavelet w = source_wavelet(WaveletKind::single_cycle_sine);
  Wavelet arrival = w;
  arrival.onset += distance / 2500.0;
  const std::vector<double> source = sample(w, kDt, 2048);
  const std::vector<double> receiver = with_noise(sample(arrival, kDt, 2048), 60.0, 5);
  const std::vector<TravelTime> all = travel_times(source, receiver, kDt, distance);
  ASSERT_EQ(all.size(), std::size(kAllMethods));
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].method, kAllMethods[i]);
    EXPECT_NEAR(all[i].velocity, 2500.0, 2500.0 * 0.01) << method_name(all[i].method);
    EXPECT_NEAR(all[i].travel_time * all[i].velocity, distance, 1e-12);
    EXPECT_GT(all[i].quality, 0.9);
  }
  EXPECT_NEAR(all[0].source_time, peak_time(w), 0.01 * kDt);  // t_travel = t_peak - 1/(4f)
  // Without a source, the receiver times count from the first sample.
  const std::vector<TravelTime> alone = travel_times({}, receiver, kDt, distance);
  EXPECT_NEAR(alone[0].travel_time, peak_time(arrival), 0.02 * kDt);
  EXPECT_TRUE(std::isnan(alone[4].travel_time));  // cross-correlation needs a source
}

TEST(SignalTravelTimes, MethodNamesRoundTrip) {
  for (Method m : kAllMethods) EXPECT_EQ(parse_method(method_name(m)), m);
  EXPECT_FALSE(parse_method("first peak").has_value());
  EXPECT_EQ(method_names(),
            "first-peak, threshold, aic, sta-lta, cross-correlation, envelope-peak");
}
