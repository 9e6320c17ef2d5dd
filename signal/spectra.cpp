#include "signal/spectra.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "signal/fft.hpp"
#include "signal/pickers.hpp"

namespace grainwave::signal {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void require_positive_dt(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("sample interval dt must be positive and finite");
  }
}

// Moving sum over +-half bins (fewer at the ends).
template <typename T>
std::vector<T> moving_sum(const std::vector<T>& v, int half) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(v.size());
  std::vector<T> prefix(v.size() + 1, T{});
  for (std::ptrdiff_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + v[i];
  std::vector<T> out(v.size());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, i - half);
    const std::ptrdiff_t hi = std::min<std::ptrdiff_t>(n, i + half + 1);
    out[i] = prefix[hi] - prefix[lo];
  }
  return out;
}

}  // namespace

AmplitudeSpectrum amplitude_spectrum(std::span<const double> x, double dt, int pad_factor) {
  require_positive_dt(dt);
  const std::size_t n = next_fast_size(
      std::max<std::size_t>(1, static_cast<std::size_t>(std::max(1, pad_factor)) * x.size()));
  RealFft fft(n);
  const std::vector<Complex> spectrum = fft.forward(x);
  AmplitudeSpectrum out;
  out.frequency.resize(spectrum.size());
  out.amplitude.resize(spectrum.size());
  for (std::size_t k = 0; k < spectrum.size(); ++k) {
    out.frequency[k] = bin_frequency(k, n, dt);
    out.amplitude[k] = std::abs(spectrum[k]) * dt;
  }
  return out;
}

double dominant_frequency(std::span<const double> x, double dt) {
  const AmplitudeSpectrum s = amplitude_spectrum(x, dt);
  if (s.amplitude.size() < 2) return 0.0;
  const auto peak = std::max_element(s.amplitude.begin() + 1, s.amplitude.end());
  return *peak > 0.0 ? s.frequency[static_cast<std::size_t>(peak - s.amplitude.begin())] : 0.0;
}

std::vector<std::complex<double>> analytic_signal(std::span<const double> x) {
  const std::size_t n = next_fast_size(std::max<std::size_t>(2, 2 * x.size()));
  RealFft fft(n);
  std::vector<Complex> spectrum = fft.forward(x);
  // Hilbert transform: multiply by -i sign(f); DC and Nyquist carry no quadrature part.
  for (std::size_t k = 0; k < spectrum.size(); ++k) {
    const bool edge = k == 0 || (n % 2 == 0 && k == n / 2);
    spectrum[k] = edge ? Complex{} : Complex{0.0, -1.0} * spectrum[k];
  }
  const std::vector<double> quadrature = fft.inverse(spectrum);
  std::vector<std::complex<double>> z(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) z[i] = {x[i], quadrature[i]};
  return z;
}

std::vector<double> envelope(std::span<const double> x) {
  const std::vector<std::complex<double>> z = analytic_signal(x);
  std::vector<double> e(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) e[i] = std::abs(z[i]);
  return e;
}

std::vector<double> band_pass(std::span<const double> x, double dt, double f_low, double f_high,
                              int order) {
  require_positive_dt(dt);
  if (order < 1) throw std::invalid_argument("band_pass: order must be at least 1");
  if (f_low < 0.0 || f_high < 0.0 || (f_high > 0.0 && f_high <= f_low)) {
    throw std::invalid_argument("band_pass: need 0 <= f_low < f_high (or f_high = 0)");
  }
  if (x.empty()) return {};
  const std::size_t n = next_fast_size(2 * x.size());
  RealFft fft(n);
  std::vector<Complex> spectrum = fft.forward(x);
  const double nyquist = 0.5 / dt;
  const double p = 2.0 * order;
  for (std::size_t k = 0; k < spectrum.size(); ++k) {
    const double f = bin_frequency(k, n, dt);
    double gain = 1.0;
    if (f_low > 0.0) gain *= f > 0.0 ? 1.0 / (1.0 + std::pow(f_low / f, p)) : 0.0;
    if (f_high > 0.0 && f_high < nyquist) gain *= 1.0 / (1.0 + std::pow(f / f_high, p));
    spectrum[k] *= gain;
  }
  std::vector<double> y = fft.inverse(spectrum);
  y.resize(x.size());
  return y;
}

PhaseVelocityCurve phase_velocity(std::span<const double> source, std::span<const double> receiver,
                                  double dt, double distance, const PhaseVelocityOptions& options) {
  require_positive_dt(dt);
  if (!(distance > 0.0)) throw std::invalid_argument("phase_velocity: distance must be positive");
  PhaseVelocityCurve curve;
  if (source.size() < 4 || receiver.size() < 4) return curve;
  const Pick bulk = cross_correlation_delay(source, receiver, dt);
  if (!bulk.found()) return curve;
  curve.bulk_delay = bulk.time;

  const std::size_t longest = std::max(source.size(), receiver.size());
  const std::size_t n =
      next_fast_size(std::max(static_cast<std::size_t>(std::max(1, options.pad_factor)) * longest,
                              source.size() + receiver.size()));
  RealFft fft(n);
  const std::vector<Complex> xs = fft.forward(source);
  const std::vector<Complex> xr = fft.forward(receiver);
  const std::size_t bins = xs.size();

  // Cross-spectrum with the bulk delay taken out, and the power spectra.
  std::vector<Complex> cross(bins);
  std::vector<double> power_s(bins), power_r(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    const double w = kTwoPi * bin_frequency(k, n, dt);
    cross[k] = std::conj(xs[k]) * xr[k] * std::polar(1.0, w * bulk.time);
    power_s[k] = std::norm(xs[k]);
    power_r[k] = std::norm(xr[k]);
  }
  // Coherence from spectra smoothed over +-smoothing_bins. The cross-spectrum's phase still turns
  // across that window at the local group delay (relative to tau_0); that turn is estimated from
  // the mean bin-to-bin phase step and taken out before summing, so a clean but dispersive signal
  // keeps a coherence of 1 while noise, whose phase steps are random, does not.
  const int half = std::max(0, options.smoothing_bins);
  const std::vector<double> smooth_s = moving_sum(power_s, half);
  const std::vector<double> smooth_r = moving_sum(power_r, half);
  std::vector<double> coherence(bins, 0.0), turn(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) {
    const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, static_cast<std::ptrdiff_t>(k) - half);
    const std::ptrdiff_t hi = std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(bins) - 1,
                                                       static_cast<std::ptrdiff_t>(k) + half);
    Complex steps{};
    for (std::ptrdiff_t j = lo; j < hi; ++j) steps += cross[j + 1] * std::conj(cross[j]);
    turn[k] = std::arg(steps);
    Complex sum{};
    for (std::ptrdiff_t j = lo; j <= hi; ++j) {
      const double offset = static_cast<double>(j - static_cast<std::ptrdiff_t>(k));
      sum += cross[j] * std::polar(1.0, -turn[k] * offset);
    }
    const double denominator = smooth_s[k] * smooth_r[k];
    coherence[k] = denominator > 0.0 ? std::norm(sum) / denominator : 0.0;
  }

  // The band: the run of contiguous bins passing every criterion that carries the most
  // cross-spectral amplitude (usually the one around the cross-spectrum's peak; when the peak
  // itself is incoherent, e.g. a pulse near the lattice cut-off, the strongest coherent run).
  const double max_s = std::sqrt(*std::max_element(power_s.begin() + 1, power_s.end()));
  const double max_r = std::sqrt(*std::max_element(power_r.begin() + 1, power_r.end()));
  auto usable = [&](std::size_t k) {
    return k >= 1 && coherence[k] >= options.min_coherence &&
           std::sqrt(power_s[k]) >= options.min_relative_amplitude * max_s &&
           std::sqrt(power_r[k]) >= options.min_relative_amplitude * max_r;
  };
  std::size_t lo = 0, hi = 0;
  double strongest = -1.0;
  for (std::size_t k = 1; k < bins;) {
    if (!usable(k)) {
      ++k;
      continue;
    }
    const std::size_t start = k;
    double amplitude = 0.0;
    for (; k < bins && usable(k); ++k) amplitude += std::abs(cross[k]);
    if (amplitude > strongest) {
      strongest = amplitude;
      lo = start;
      hi = k - 1;
    }
  }
  if (strongest < 0.0 || hi - lo + 1 < 3) return curve;

  // Unwrap psi over the band, then fix its 2 pi branch so that a straight line through the
  // lowest third of the band meets w = 0 within (-pi, pi]: psi -> 0 as w -> 0.
  const std::size_t count = hi - lo + 1;
  std::vector<double> w(count), psi(count);
  for (std::size_t i = 0; i < count; ++i) {
    w[i] = kTwoPi * bin_frequency(lo + i, n, dt);
    psi[i] = std::arg(cross[lo + i]);
    if (i > 0) {
      const double step = psi[i] - psi[i - 1];
      psi[i] -= kTwoPi * std::round(step / kTwoPi);
    }
  }
  const std::size_t fit = std::max<std::size_t>(3, count / 3);
  double sw = 0, sp = 0, sww = 0, swp = 0;
  for (std::size_t i = 0; i < fit; ++i) {
    sw += w[i];
    sp += psi[i];
    sww += w[i] * w[i];
    swp += w[i] * psi[i];
  }
  const double m = static_cast<double>(fit);
  const double slope = (m * swp - sw * sp) / (m * sww - sw * sw);
  const double intercept = (sp - slope * sw) / m;
  const double branch = kTwoPi * std::round(intercept / kTwoPi);
  for (double& p : psi) p -= branch;

  // Group delay from the smoothed phase step per bin. A frequency whose energy reaches the
  // receiver near or after the end of the record has a truncated, wrong phase (and, measured on
  // the truncated record, a group delay that looks just short of the end): bins whose group
  // delay is beyond 90 % of the record, less the source's duration, are trimmed off the band.
  const double bin_width = kTwoPi * bin_frequency(1, n, dt);
  const double record = static_cast<double>(receiver.size()) * dt;
  double total = 0.0, emitted = 0.0;
  for (double v : source) total += v * v;
  std::size_t last = 0;
  while (last < source.size() && emitted < 0.99 * total) {
    emitted += source[last] * source[last];
    ++last;
  }
  const double duration =
      options.source_duration > 0.0 ? options.source_duration : static_cast<double>(last) * dt;
  const double latest_arrival = 0.9 * record - duration;
  std::vector<PhaseVelocityPoint> points(count);
  for (std::size_t i = 0; i < count; ++i) {
    PhaseVelocityPoint& point = points[i];
    point.frequency = w[i] / kTwoPi;
    point.phase_velocity = distance / (bulk.time - psi[i] / w[i]);
    point.group_delay = bulk.time - turn[lo + i] / bin_width;
    point.group_velocity = distance / point.group_delay;
    point.coherence = coherence[lo + i];
    const double coh = std::clamp(point.coherence, 1e-12, 1.0);
    point.uncertainty =
        std::sqrt((1.0 - coh) / (2.0 * coh)) / std::abs(w[i] * distance / point.phase_velocity);
  }
  // Over less than a wavelength or so a phase error of a few mrad is a large velocity error (it is
  // divided by the travel in radians): such low frequencies are trimmed off as well.
  auto reliable = [&](const PhaseVelocityPoint& p) {
    const double wavelengths = p.frequency * distance / p.phase_velocity;
    return p.group_delay > 0.0 && p.group_delay <= latest_arrival && p.phase_velocity > 0.0 &&
           wavelengths >= options.min_wavelengths && p.uncertainty <= options.max_uncertainty;
  };
  std::size_t first = 0, end = count;
  while (first < end && !reliable(points[first])) ++first;
  while (end > first && !reliable(points[end - 1])) --end;
  curve.points.assign(points.begin() + static_cast<std::ptrdiff_t>(first),
                      points.begin() + static_cast<std::ptrdiff_t>(end));
  return curve;
}

}  // namespace grainwave::signal
