#pragma once
// Arrival pickers on uniformly sampled real series. Times are in seconds from the first sample
// (sample k is at k dt). Each picker returns a time and a quality figure in [0, 1]: an estimate
// of the fraction of the power in the pick's window that is signal, s^2 / (1 + s^2) for an
// amplitude signal-to-noise ratio s. It is 1 on a noise-free trace and falls as noise grows;
// 0 with a NaN time means nothing was found.
//
// Noise is estimated from the trace itself (noise_rms): traces need a quiet stretch (before the
// arrival, or after the coda) of at least a quarter of their length for the estimate to be
// pure noise; otherwise noise is overestimated and the quality figures are conservative.
#include <cstddef>
#include <limits>
#include <span>

namespace grainwave::signal {

struct Pick {
  double time = std::numeric_limits<double>::quiet_NaN();  // s
  double quality = 0.0;
  bool found() const { return time == time; }
};

struct PickOptions {
  // +1 picks maxima, -1 minima (the sign of the expected first motion).
  int polarity = +1;
  // First peak: the first lobe (run between zero crossings) reaching this fraction of the
  // trace's largest value and noise_factor times its noise RMS; its maximum is the pick.
  double peak_min_fraction = 0.2;
  double noise_factor = 5.0;
  // Threshold onset: the last crossing, before the first peak, of this fraction of the first
  // peak's amplitude, raised to threshold_noise_factor x noise RMS where noise is larger.
  double threshold_fraction = 0.1;
  double threshold_noise_factor = 3.0;
  // STA/LTA on the squared trace: windows in seconds (0: STA = one dominant period,
  // LTA = 10 STA windows); trigger when STA / LTA first reaches sta_lta_trigger. The LTA is
  // floored at the square of the larger of sta_lta_floor x the trace's peak amplitude and its
  // noise RMS, so that a noise-free trace, whose LTA before the arrival is 0, triggers at a
  // finite level (that of noise 20 log10(sta_lta_floor) dB below the peak).
  double sta_window = 0.0;
  double lta_window = 0.0;
  double sta_lta_trigger = 5.0;
  double sta_lta_floor = 0.01;
  // Cross-correlation: search only delays >= 0 (receiver after source).
  bool nonnegative_delay = true;
};

// Robust noise level: the lower quartile of the standard deviations of consecutive windows of
// max(8, n / 64) samples, scaled to be unbiased for Gaussian white noise. 0 for a trace with a
// silent stretch.
double noise_rms(std::span<const double> x);

// +1 or -1: the sign of the first sample whose magnitude reaches 10 % of the trace's largest
// magnitude and 5 x its noise RMS (the first motion).
int first_motion_polarity(std::span<const double> x);

// The paper's pick (docs/theory.md §6.7): the first peak, refined to sub-sample precision by a
// parabola through the peak sample and its two neighbours.
Pick first_peak(std::span<const double> x, double dt, const PickOptions& = {});

// Onset where the trace first rises through threshold_fraction of its first peak (on the cubic
// through the four samples around the crossing), searched backwards from the first peak so that
// noise before the arrival cannot trigger it.
Pick threshold_onset(std::span<const double> x, double dt, const PickOptions& = {});

// Maeda (1985) AIC onset on the window from the first sample to the first peak:
//   AIC(k) = k log var(x[0, k)) + (N - k - 1) log var(x[k, N)),
// the pick is the minimum, reported at (k - 1/2) dt, halfway between the last sample of the
// noise part and the first of the signal part (sample resolution: no sub-sample refinement).
Pick aic_onset(std::span<const double> x, double dt, const PickOptions& = {});

// STA/LTA trigger time, interpolated linearly between the two samples around the crossing.
Pick sta_lta_trigger(std::span<const double> x, double dt, const PickOptions& = {});

// Peak of the envelope (analytic-signal magnitude, spectra.hpp), parabolic sub-sample refinement.
Pick envelope_peak(std::span<const double> x, double dt, const PickOptions& = {});

// Delay of `receiver` relative to `source` (s, positive when the receiver lags) at the maximum
// of their cross-correlation, computed by FFT and refined to sub-sample precision by Newton's
// method on the correlation's band-limited (trigonometric) interpolant. Quality: the squared
// normalised correlation coefficient at the peak (0 if negative).
Pick cross_correlation_delay(std::span<const double> source, std::span<const double> receiver,
                             double dt, const PickOptions& = {});

}  // namespace grainwave::signal
