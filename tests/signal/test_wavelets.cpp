// Source wavelets: support, peak times, symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "signal/wavelets.hpp"

using namespace grainwave::signal;

TEST(SignalWavelets, SingleCycleSineIsThePapersPulse) {
  const Wavelet w{WaveletKind::single_cycle_sine, 500e3, 3, 2e-6};
  EXPECT_DOUBLE_EQ(duration(w), 2e-6);
  EXPECT_DOUBLE_EQ(evaluate(w, 1.9e-6), 0.0);
  EXPECT_DOUBLE_EQ(evaluate(w, 4.1e-6), 0.0);
  EXPECT_NEAR(evaluate(w, 2.5e-6), 1.0, 1e-12);  // onset + 1/(4f)
  EXPECT_NEAR(evaluate(w, 3.5e-6), -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(peak_time(w), 2.5e-6);
}

TEST(SignalWavelets, ToneBurstAndRickerAreSymmetricAboutTheirPeak) {
  for (WaveletKind kind : {WaveletKind::hann_tone_burst, WaveletKind::ricker}) {
    const Wavelet w{kind, 400e3, 4, 1e-6};
    const double centre = peak_time(w);
    EXPECT_NEAR(centre, w.onset + 0.5 * duration(w), 1e-18);
    EXPECT_NEAR(evaluate(w, centre), 1.0, 1e-12);
    for (double s : {0.1e-6, 0.37e-6, 1.2e-6, 3e-6}) {
      EXPECT_NEAR(evaluate(w, centre + s), evaluate(w, centre - s), 1e-12);
      EXPECT_LE(evaluate(w, centre + s), 1.0);
    }
  }
  const Wavelet ricker{WaveletKind::ricker, 1e6, 3, 0.0};
  // Zero crossings of the Ricker at +-1/(pi f sqrt 2) from its centre, 1.5 periods in.
  EXPECT_DOUBLE_EQ(peak_time(ricker), 1.5e-6);
  EXPECT_NEAR(evaluate(ricker, 1.5e-6 + 1.0 / (std::numbers::pi * 1e6 * std::sqrt(2.0))), 0.0,
              1e-12);
  EXPECT_THROW(duration(Wavelet{WaveletKind::ricker, 0.0, 3, 0.0}), std::invalid_argument);
}

TEST(SignalWavelets, SampleEvaluatesOnTheGrid) {
  const Wavelet w{WaveletKind::single_cycle_sine, 1e6, 3, 0.0};
  const std::vector<double> x = sample(w, 1e-7, 12);
  ASSERT_EQ(x.size(), 12u);
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_DOUBLE_EQ(x[k], evaluate(w, k * 1e-7));
}
