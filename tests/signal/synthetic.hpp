#pragma once
// Synthetic traces with known answers for the signal tests: seeded white noise at a stated SNR,
// and exact propagation through the 1-D chain dispersion of docs/theory.md §7.4 (d).
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "signal/fft.hpp"

namespace grainwave::signal::testing {

// SNR in dB = 20 log10(peak |x| / noise RMS): Gaussian white noise, reproducible by seed.
inline std::vector<double> with_noise(std::span<const double> x, double snr_db,
                                      std::uint64_t seed) {
  double peak = 0.0;
  for (double v : x) peak = std::max(peak, std::abs(v));
  const double sigma = peak * std::pow(10.0, -snr_db / 20.0);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> y(x.begin(), x.end());
  for (double& v : y) v += normal(rng);
  return y;
}

// 1-D chain of mass m, spring k, spacing a (docs/theory.md §7.4 d): w(q) = w_c |sin(q a / 2)|,
// w_c = 2 sqrt(k/m), V_0 = a sqrt(k/m).
struct Chain {
  double mass = 1.0;
  double stiffness = 1.0;
  double spacing = 1.0;
  double omega_c() const { return 2.0 * std::sqrt(stiffness / mass); }
  double f_c() const { return omega_c() / (2.0 * std::numbers::pi); }
  double v0() const { return spacing * std::sqrt(stiffness / mass); }
  double phase_velocity(double f) const {
    const double w = 2.0 * std::numbers::pi * f;
    return 0.5 * spacing * w / std::asin(w / omega_c());
  }
  double group_velocity(double f) const {
    const double r = 2.0 * std::numbers::pi * f / omega_c();
    return v0() * std::sqrt(1.0 - r * r);
  }
};

// The motion `spacings` nodes down a semi-infinite chain driven by `source` at node 0, with no
// wave coming back: every frequency is multiplied by exp(-i q(w) n a) (propagating below the
// cut-off, (-1)^n exp(-kappa n) above it, cosh(kappa / 2) = w / w_c). The series is zero-padded
// to `padded` samples (the result wraps around beyond that) and cut back to source.size().
inline std::vector<double> propagate_through_chain(std::span<const double> source, double dt,
                                                   const Chain& chain, double spacings,
                                                   std::size_t padded) {
  RealFft fft(next_fast_size(std::max(padded, source.size())));
  std::vector<Complex> spectrum = fft.forward(source);
  for (std::size_t k = 0; k < spectrum.size(); ++k) {
    const double w = 2.0 * std::numbers::pi * bin_frequency(k, fft.size(), dt);
    const double r = w / chain.omega_c();
    Complex transfer;
    if (r < 1.0) {
      const double qa = 2.0 * std::asin(r);
      transfer = std::polar(1.0, -qa * spacings);
    } else {
      const double kappa = 2.0 * std::acosh(r);
      transfer = std::polar(std::exp(-kappa * spacings), -std::numbers::pi * spacings);
    }
    spectrum[k] *= transfer;
  }
  std::vector<double> out = fft.inverse(spectrum);
  out.resize(source.size());
  return out;
}

}  // namespace grainwave::signal::testing
