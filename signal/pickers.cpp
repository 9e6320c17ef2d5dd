#include "signal/pickers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "common/nan.hpp"
#include "signal/fft.hpp"
#include "signal/spectra.hpp"

namespace grainwave::signal {
namespace {

void require_positive_dt(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("sample interval dt must be positive and finite");
  }
}

// s^2 / (1 + s^2) for amplitude ratio s = amplitude / noise (1 when there is no noise).
double quality_from_snr(double amplitude, double noise) {
  if (!(amplitude > 0.0)) return 0.0;
  if (noise <= 0.0) return 1.0;
  const double s2 = (amplitude / noise) * (amplitude / noise);
  return s2 / (1.0 + s2);
}

// Vertex offset in (-0.5, 0.5) samples of the parabola through (-1, a), (0, b), (1, c).
double parabolic_offset(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (curvature >= 0.0) return 0.0;
  return std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
}

double refined_index(const std::vector<double>& y, std::size_t i) {
  if (i == 0 || i + 1 >= y.size()) return static_cast<double>(i);
  return static_cast<double>(i) + parabolic_offset(y[i - 1], y[i], y[i + 1]);
}

std::vector<double> signed_copy(std::span<const double> x, int polarity) {
  const double sign = polarity < 0 ? -1.0 : 1.0;
  std::vector<double> y(x.begin(), x.end());
  for (double& v : y) v *= sign;
  return y;
}

// The first peak of y (already multiplied by the polarity): sample index and noise level.
struct PeakSample {
  std::size_t index = 0;
  bool found = false;
  double noise = 0.0;
};

PeakSample first_peak_sample(const std::vector<double>& y, const PickOptions& options) {
  PeakSample out;
  if (y.size() < 3) return out;
  out.noise = noise_rms(y);
  const double largest = *std::max_element(y.begin(), y.end());
  if (!(largest > 0.0)) return out;
  const double level =
      std::max(options.peak_min_fraction * largest, options.noise_factor * out.noise);
  if (level >= largest && out.noise > 0.0) return out;
  std::size_t i = 0;
  while (i < y.size() && y[i] < level) ++i;
  if (i == y.size()) return out;
  // The lobe runs to the next zero crossing; its maximum is the peak.
  std::size_t best = i;
  for (std::size_t j = i; j < y.size() && y[j] > 0.0; ++j) {
    if (y[j] > y[best]) best = j;
  }
  out.index = best;
  out.found = true;
  return out;
}

// Where y crosses `level` between samples i (below) and i + 1 (at or above): on the cubic through
// samples i - 1 .. i + 2 where they exist (bisection; the cubic is monotonic enough there for
// the bracket to hold), else on the straight line through i and i + 1.
double crossing_between(const std::vector<double>& y, std::size_t i, double level) {
  const double linear = static_cast<double>(i) + (level - y[i]) / (y[i + 1] - y[i]);
  if (i == 0 || i + 2 >= y.size()) return linear;
  const double a = y[i - 1], b = y[i], c = y[i + 1], d = y[i + 2];
  // Lagrange cubic through (-1, a), (0, b), (1, c), (2, d), evaluated at s in [0, 1].
  auto cubic = [&](double s) {
    return -a * s * (s - 1) * (s - 2) / 6 + b * (s + 1) * (s - 1) * (s - 2) / 2 -
           c * (s + 1) * s * (s - 2) / 2 + d * (s + 1) * s * (s - 1) / 6;
  };
  double lo = 0.0, hi = 1.0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (cubic(mid) < level ? lo : hi) = mid;
  }
  return static_cast<double>(i) + 0.5 * (lo + hi);
}

}  // namespace

double noise_rms(std::span<const double> x) {
  if (x.size() < 2) return 0.0;
  const std::size_t width = std::max<std::size_t>(8, x.size() / 64);
  const std::size_t windows = std::max<std::size_t>(1, x.size() / width);
  const std::size_t used = std::min(width, x.size());
  std::vector<double> deviations;
  deviations.reserve(windows);
  for (std::size_t w = 0; w < windows; ++w) {
    const std::size_t begin = w * width;
    const std::size_t end = std::min(x.size(), begin + used);
    double mean = 0.0;
    for (std::size_t i = begin; i < end; ++i) mean += x[i];
    mean /= static_cast<double>(end - begin);
    double square = 0.0;
    for (std::size_t i = begin; i < end; ++i) square += (x[i] - mean) * (x[i] - mean);
    deviations.push_back(std::sqrt(square / static_cast<double>(end - begin)));
  }
  const std::size_t quartile = deviations.size() / 4;
  std::nth_element(deviations.begin(), deviations.begin() + static_cast<std::ptrdiff_t>(quartile),
                   deviations.end());
  // For Gaussian white noise a window's standard deviation is ~ normal with mean
  // sigma (1 - 1/(4w)) and spread sigma / sqrt(2w): dividing the lower quartile by
  // 1 - 1/(4w) - 0.674 / sqrt(2w) makes the estimate unbiased there.
  const double w = static_cast<double>(used);
  return deviations[quartile] / (1.0 - 0.25 / w - 0.674 / std::sqrt(2.0 * w));
}

int first_motion_polarity(std::span<const double> x) {
  double largest = 0.0;
  for (double v : x) largest = std::max(largest, std::abs(v));
  const double level = std::max(0.1 * largest, 5.0 * noise_rms(x));
  for (double v : x) {
    if (std::abs(v) >= level && v != 0.0) return v > 0.0 ? 1 : -1;
  }
  return 1;
}

Pick first_peak(std::span<const double> x, double dt, const PickOptions& options) {
  require_positive_dt(dt);
  const std::vector<double> y = signed_copy(x, options.polarity);
  const PeakSample peak = first_peak_sample(y, options);
  if (!peak.found) return {};
  return {refined_index(y, peak.index) * dt, quality_from_snr(y[peak.index], peak.noise)};
}

Pick threshold_onset(std::span<const double> x, double dt, const PickOptions& options) {
  require_positive_dt(dt);
  const std::vector<double> y = signed_copy(x, options.polarity);
  const PeakSample peak = first_peak_sample(y, options);
  if (!peak.found) return {};
  const double amplitude = y[peak.index];
  const double level =
      std::max(options.threshold_fraction * amplitude, options.threshold_noise_factor * peak.noise);
  if (level >= amplitude) return {};
  std::size_t j = peak.index;
  while (j > 0 && y[j - 1] >= level) --j;
  double time = 0.0;
  if (j > 0) time = crossing_between(y, j - 1, level) * dt;
  return {time, quality_from_snr(amplitude, peak.noise)};
}

Pick aic_onset(std::span<const double> x, double dt, const PickOptions& options) {
  require_positive_dt(dt);
  const std::vector<double> y = signed_copy(x, options.polarity);
  const PeakSample peak = first_peak_sample(y, options);
  if (!peak.found) return {};
  // A pulse that starts at the first sample (a DEM source) leaves no noise part: the window is
  // then led by zeros, the trace taken as zero before it starts, to at least 8 samples.
  const std::size_t lead = peak.index + 1 < 8 ? 8 - (peak.index + 1) : 0;
  const std::size_t n = lead + peak.index + 1;
  // Prefix sums give each part's variance in O(1).
  std::vector<double> sum(n + 1, 0.0), square(n + 1, 0.0);
  double largest_square = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = i < lead ? 0.0 : y[i - lead];
    sum[i + 1] = sum[i] + v;
    square[i + 1] = square[i] + v * v;
    largest_square = std::max(largest_square, v * v);
  }
  // A variance floor far below any real one keeps log() finite on noise-free data.
  const double floor = 1e-30 * largest_square + std::numeric_limits<double>::min();
  auto variance = [&](std::size_t begin, std::size_t end) {
    const double count = static_cast<double>(end - begin);
    const double mean = (sum[end] - sum[begin]) / count;
    return std::max((square[end] - square[begin]) / count - mean * mean, 0.0) + floor;
  };
  std::size_t best = 1;
  double best_aic = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double aic = static_cast<double>(k) * std::log(variance(0, k)) +
                       static_cast<double>(n - k - 1) * std::log(variance(k, n));
    if (aic < best_aic) {
      best_aic = aic;
      best = k;
    }
  }
  const double noise_power = variance(0, best) - floor;
  const double signal_power = (square[n] - square[best]) / static_cast<double>(n - best);
  const double quality = signal_power > 0.0 ? std::max(0.0, 1.0 - noise_power / signal_power) : 0.0;
  return {(static_cast<double>(best) - static_cast<double>(lead) - 0.5) * dt, quality};
}

Pick sta_lta_trigger(std::span<const double> x, double dt, const PickOptions& options) {
  require_positive_dt(dt);
  const std::size_t n = x.size();
  if (n < 4) return {};
  double sta_seconds = options.sta_window;
  if (!(sta_seconds > 0.0)) {
    const double f = dominant_frequency(x, dt);
    if (!(f > 0.0)) return {};
    sta_seconds = 1.0 / f;
  }
  const double lta_seconds = options.lta_window > 0.0 ? options.lta_window : 10.0 * sta_seconds;
  const std::size_t sta =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(sta_seconds / dt)));
  const std::size_t lta =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(lta_seconds / dt)));

  std::vector<double> energy(n + 1, 0.0);  // prefix sums of x^2
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    energy[i + 1] = energy[i] + x[i] * x[i];
    largest = std::max(largest, std::abs(x[i]));
  }
  if (!(largest > 0.0)) return {};
  // The noise estimate also floors the LTA: near the start of the trace the LTA window holds only
  // a few samples, whose mean square can be far below the noise power.
  const double noise = noise_rms(x);
  const double floor = std::max(options.sta_lta_floor * largest, noise) *
                       std::max(options.sta_lta_floor * largest, noise);
  // STA over the sta samples ending at k, the trace taken as zero before its first sample (a
  // partial window of one or two noise samples would trigger at random); LTA over the lta
  // samples just before them, fewer near the start, where the floor holds it up.
  auto ratio = [&](std::size_t k) {
    const std::size_t sta_begin = k + 1 >= sta ? k + 1 - sta : 0;
    const double short_term = (energy[k + 1] - energy[sta_begin]) / static_cast<double>(sta);
    const std::size_t lta_begin = sta_begin >= lta ? sta_begin - lta : 0;
    const double long_term = sta_begin > lta_begin ? (energy[sta_begin] - energy[lta_begin]) /
                                                         static_cast<double>(sta_begin - lta_begin)
                                                   : 0.0;
    return short_term / std::max(long_term, floor);
  };
  double time = kNaN;
  double previous = 0.0;
  double highest = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = ratio(k);
    highest = std::max(highest, r);
    if (std::isnan(time) && r >= options.sta_lta_trigger) {
      time = k == 0 ? 0.0
                    : (static_cast<double>(k - 1) +
                       (options.sta_lta_trigger - previous) / (r - previous)) *
                          dt;
    }
    previous = r;
  }
  if (std::isnan(time)) return {};
  return {time, highest > 1.0 ? (highest - 1.0) / highest : 0.0};
}

Pick envelope_peak(std::span<const double> x, double dt, const PickOptions&) {
  require_positive_dt(dt);
  if (x.size() < 3) return {};
  const std::vector<double> e = envelope(x);
  const auto peak = std::max_element(e.begin(), e.end());
  if (!(*peak > 0.0)) return {};
  const std::size_t i = static_cast<std::size_t>(peak - e.begin());
  return {refined_index(e, i) * dt, quality_from_snr(*peak, noise_rms(x))};
}

Pick cross_correlation_delay(std::span<const double> source, std::span<const double> receiver,
                             double dt, const PickOptions& options) {
  require_positive_dt(dt);
  if (source.size() < 2 || receiver.size() < 2) return {};
  const std::size_t n = next_fast_size(source.size() + receiver.size() - 1);
  RealFft fft(n);
  const std::vector<Complex> xs = fft.forward(source);
  const std::vector<Complex> xr = fft.forward(receiver);
  std::vector<Complex> cross(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k) cross[k] = std::conj(xs[k]) * xr[k];
  // c[m] = sum_i source[i] receiver[i + m]; negative lags sit at the end of the array.
  const std::vector<double> c = fft.inverse(cross);
  const std::ptrdiff_t min_lag =
      options.nonnegative_delay ? 0 : -static_cast<std::ptrdiff_t>(source.size() - 1);
  const std::ptrdiff_t max_lag = static_cast<std::ptrdiff_t>(receiver.size() - 1);
  const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(n);
  auto at = [&](std::ptrdiff_t lag) { return c[static_cast<std::size_t>((lag + size) % size)]; };
  std::ptrdiff_t best = min_lag;
  for (std::ptrdiff_t lag = min_lag; lag <= max_lag; ++lag) {
    if (at(lag) > at(best)) best = lag;
  }
  if (!(at(best) > 0.0)) return {};

  // Sub-sample: parabola, then Newton on c(tau) = (1/n) sum_k a_k Re(C_k e^{i w_k tau}).
  double tau = static_cast<double>(best);
  double peak_value = at(best);
  if (best > min_lag && best < max_lag) {
    tau += parabolic_offset(at(best - 1), at(best), at(best + 1));
    for (int iteration = 0; iteration < 8; ++iteration) {
      double first = 0.0, second = 0.0;
      for (std::size_t k = 1; k < cross.size(); ++k) {
        const double weight = (n % 2 == 0 && k == n / 2) ? 1.0 : 2.0;
        const double w = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
        const Complex term = cross[k] * std::polar(1.0, w * tau);
        first -= weight * w * term.imag();
        second -= weight * w * w * term.real();
      }
      if (!(second < 0.0)) break;
      const double step = std::clamp(-first / second, -0.5, 0.5);
      tau += step;
      if (std::abs(step) < 1e-10) break;
    }
    tau = std::clamp(tau, static_cast<double>(best) - 1.0, static_cast<double>(best) + 1.0);
    double value = cross[0].real();
    for (std::size_t k = 1; k < cross.size(); ++k) {
      const double weight = (n % 2 == 0 && k == n / 2) ? 1.0 : 2.0;
      const double w = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
      value += weight * (cross[k] * std::polar(1.0, w * tau)).real();
    }
    peak_value = std::max(peak_value, value / static_cast<double>(n));
  }
  double energy_s = 0.0, energy_r = 0.0;
  for (double v : source) energy_s += v * v;
  for (double v : receiver) energy_r += v * v;
  const double rho = peak_value / std::sqrt(energy_s * energy_r);
  return {tau * dt, rho > 0.0 ? std::min(1.0, rho * rho) : 0.0};
}

}  // namespace grainwave::signal
