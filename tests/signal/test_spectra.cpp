// Spectral tools: Hilbert envelope, zero-phase band-pass, amplitude spectrum, dominant frequency.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "signal/pickers.hpp"
#include "signal/spectra.hpp"
#include "signal/wavelets.hpp"

using namespace grainwave::signal;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1e-7;
}  // namespace

TEST(SignalSpectra, HilbertEnvelopeOfAModulatedToneIsItsModulation) {
  // a(t) cos(2 pi f t + 0.7), a Gaussian of width 8 us on a 1 MHz carrier: the spectra of a and
  // of the carrier do not overlap (Bedrosian), so the envelope is a(t) itself.
  const std::size_t n = 2000;
  const double centre = 100e-6, width = 8e-6, carrier = 1e6;
  std::vector<double> x(n), modulation(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = i * kDt;
    modulation[i] = 2.5 * std::exp(-std::pow((t - centre) / width, 2));
    x[i] = modulation[i] * std::cos(2 * kPi * carrier * t + 0.7);
  }
  const std::vector<double> e = envelope(x);
  ASSERT_EQ(e.size(), n);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(e[i] - modulation[i]));
  EXPECT_LT(worst, 1e-6 * 2.5);
  // Its peak, picked with the parabola, is the modulation's centre.
  EXPECT_NEAR(envelope_peak(x, kDt).time, centre, 1e-3 * kDt);
  // The analytic signal's phase turns at the carrier frequency.
  const std::vector<std::complex<double>> z = analytic_signal(x);
  const double turn = std::arg(z[1001] * std::conj(z[1000]));
  EXPECT_NEAR(turn, 2 * kPi * carrier * kDt, 1e-6);
}

TEST(SignalSpectra, BandPassIsZeroPhaseAndRemovesOutOfBandEnergy) {
  // A Ricker (symmetric) plus a 4 MHz tone; band 100 kHz - 1 MHz.
  const Wavelet ricker{WaveletKind::ricker, 400e3, 3, 40.25e-6};  // centre 44 us
  const std::size_t n = 1000;
  std::vector<double> pulse = sample(ricker, kDt, n), noisy = pulse;
  for (std::size_t i = 0; i < n; ++i) noisy[i] += 0.5 * std::sin(2 * kPi * 4e6 * i * kDt);
  const std::vector<double> y = band_pass(noisy, kDt, 100e3, 1e6);
  ASSERT_EQ(y.size(), n);
  // Symmetric about the Ricker's centre (sample 440), so no shift of its peak.
  const std::size_t c = 440;
  ASSERT_NEAR(peak_time(ricker), c * kDt, 1e-15);
  double asymmetry = 0.0;
  for (std::size_t s = 1; s < 300; ++s)
    asymmetry = std::max(asymmetry, std::abs(y[c + s] - y[c - s]));
  EXPECT_LT(asymmetry, 1e-3);
  EXPECT_NEAR(first_peak(y, kDt).time, peak_time(ricker), 1e-3 * kDt);
  // The tone is gone: the output is the band-passed Ricker alone.
  const std::vector<double> clean = band_pass(pulse, kDt, 100e3, 1e6);
  double difference = 0.0;
  for (std::size_t i = 100; i < 900; ++i)
    difference = std::max(difference, std::abs(y[i] - clean[i]));
  // The gain at 4 MHz is (1/4)^8 = 1.5e-5; the tone's cut-off ends leak a little more.
  EXPECT_LT(difference, 2e-4);
  EXPECT_THROW(band_pass(pulse, kDt, 2e6, 1e6), std::invalid_argument);
}

TEST(SignalSpectra, AmplitudeSpectrumOfARickerMatchesItsFourierTransform) {
  // |R(f)| = 2 f^2 / (sqrt(pi) f_p^3) exp(-f^2 / f_p^2) for the Ricker of peak frequency f_p.
  const double fp = 500e3;
  const Wavelet ricker{WaveletKind::ricker, fp, 3, 10e-6};
  const std::vector<double> x = sample(ricker, kDt, 1024);
  const AmplitudeSpectrum s = amplitude_spectrum(x, kDt);
  ASSERT_EQ(s.frequency.size(), s.amplitude.size());
  double worst = 0.0;
  const double peak = 2.0 / (std::sqrt(kPi) * fp) * std::exp(-1.0);
  for (std::size_t k = 0; k < s.frequency.size(); ++k) {
    const double f = s.frequency[k];
    if (f > 3 * fp) break;
    const double exact = 2 * f * f / (std::sqrt(kPi) * fp * fp * fp) * std::exp(-f * f / (fp * fp));
    worst = std::max(worst, std::abs(s.amplitude[k] - exact) / peak);
  }
  EXPECT_LT(worst, 1e-6);
  const double bin = s.frequency[1];
  EXPECT_NEAR(dominant_frequency(x, kDt), fp, bin);
}
