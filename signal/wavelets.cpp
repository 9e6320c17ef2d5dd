#include "signal/wavelets.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace grainwave::signal {

double duration(const Wavelet& w) {
  if (!(w.frequency > 0.0)) throw std::invalid_argument("wavelet frequency must be positive");
  switch (w.kind) {
    case WaveletKind::single_cycle_sine:
      return 1.0 / w.frequency;
    case WaveletKind::hann_tone_burst:
      return w.cycles / w.frequency;
    case WaveletKind::ricker:
      return 3.0 / w.frequency;
  }
  return 0.0;
}

double evaluate(const Wavelet& w, double t) {
  const double local = t - w.onset;
  const double length = duration(w);
  if (local < 0.0 || local > length) return 0.0;
  constexpr double kPi = std::numbers::pi;
  switch (w.kind) {
    case WaveletKind::single_cycle_sine:
      return std::sin(2.0 * kPi * w.frequency * local);
    case WaveletKind::hann_tone_burst:
      return std::cos(2.0 * kPi * w.frequency * (local - 0.5 * length)) * 0.5 *
             (1.0 - std::cos(2.0 * kPi * local / length));
    case WaveletKind::ricker: {
      const double a = kPi * w.frequency * (local - 1.5 / w.frequency);
      return (1.0 - 2.0 * a * a) * std::exp(-a * a);
    }
  }
  return 0.0;
}

std::vector<double> sample(const Wavelet& w, double dt, std::size_t count) {
  std::vector<double> x(count);
  for (std::size_t k = 0; k < count; ++k) x[k] = evaluate(w, static_cast<double>(k) * dt);
  return x;
}

double peak_time(const Wavelet& w) {
  switch (w.kind) {
    case WaveletKind::single_cycle_sine:
      return w.onset + 0.25 / w.frequency;
    case WaveletKind::hann_tone_burst:
      return w.onset + 0.5 * duration(w);
    case WaveletKind::ricker:
      return w.onset + 1.5 / w.frequency;
  }
  return w.onset;
}

}  // namespace grainwave::signal
