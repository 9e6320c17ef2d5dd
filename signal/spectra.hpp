#pragma once
// Spectral estimates on uniformly sampled real series (sample interval dt, seconds; frequencies
// in Hz). All transforms zero-pad to a fast FFT size (fft.hpp), so no result wraps around.
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace grainwave::signal {

// One-sided amplitude spectrum |X(f)| dt (the continuous Fourier transform's magnitude, V s for a
// trace in V) at frequencies k / (N dt), k = 0 .. N/2, N = next fast size >= pad_factor * n.
struct AmplitudeSpectrum {
  std::vector<double> frequency;  // Hz
  std::vector<double> amplitude;
};
AmplitudeSpectrum amplitude_spectrum(std::span<const double> x, double dt, int pad_factor = 4);

// Frequency of the largest amplitude-spectrum value above DC (Hz); 0 for an all-zero series.
double dominant_frequency(std::span<const double> x, double dt);

// Analytic signal x + i H[x] (Hilbert transform by FFT, zero-padded to >= 2n so the result does
// not wrap around) and its magnitude, the envelope.
std::vector<std::complex<double>> analytic_signal(std::span<const double> x);
std::vector<double> envelope(std::span<const double> x);

// Zero-phase band-pass: the spectrum is multiplied by the real gain
//   G(f) = [1 + (f_low/f)^(2 order)]^-1 [1 + (f/f_high)^(2 order)]^-1,
// the squared magnitude of a Butterworth band-pass of that order, as a forward-backward
// (filtfilt) pass gives, but with no phase at all, so a symmetric pulse is not shifted.
// f_low = 0 makes it a low-pass, f_high = 0 (or >= Nyquist) a high-pass.
std::vector<double> band_pass(std::span<const double> x, double dt, double f_low, double f_high,
                              int order = 4);

// Phase velocity from the cross-spectrum of two traces a known distance apart (the receiver
// `distance` metres beyond the source, both on one time axis).
//
// S(f) = conj(X_s) X_r = |X_s| |X_r| exp(-i w tau_phase(f)). The bulk delay tau_0 (the
// cross-correlation delay) is taken out first, so the remaining phase psi(f) = w (tau_0 -
// tau_phase) varies slowly and unwraps reliably from the low end of the band, where |psi| < pi.
// Then V_phase = distance / (tau_0 - psi / w) and the group delay tau_group = tau_0 - d psi / dw.
// Coherence is the magnitude-squared coherence with the spectra smoothed over
// +-smoothing_bins bins: ~1 where the receiver is the source's linear response, lower where noise
// dominates. The band is the contiguous run of bins where the coherence is at least
// min_coherence and both amplitude spectra are at least min_relative_amplitude of their maxima
// (of several such runs, the one carrying the most cross-spectral amplitude), trimmed at its ends
// to frequencies whose distance spans at least min_wavelengths wavelengths, whose group delay lies
// within 90 % of the record (less the source's duration) — later energy is cut off by the record's
// end — and whose uncertainty is at most max_uncertainty. The source's duration is source_duration
// if given, else the time by which the source trace has emitted 99 % of its energy: give it when
// the near trace is a point of the medium that keeps moving after the pulse (a released
// transducer).
struct PhaseVelocityOptions {
  int pad_factor = 4;
  int smoothing_bins = 8;  // half-width, in padded bins
  double min_coherence = 0.9;
  double min_relative_amplitude = 0.05;
  double min_wavelengths = 1.0;   // the distance must span at least this many wavelengths
  double max_uncertainty = 0.01;  // relative 1-sigma of V_phase from the coherence
  double source_duration = 0.0;   // s; 0: from the source trace's energy
};
struct PhaseVelocityPoint {
  double frequency;       // Hz
  double phase_velocity;  // m/s
  double group_delay;     // s
  double group_velocity;  // m/s (distance / group delay)
  double coherence;       // 0 .. 1
  // Relative 1-sigma of phase_velocity from the phase scatter that the coherence implies,
  // sqrt((1 - coh) / (2 coh)) / (w tau_phase) (Bendat & Piersol, one spectral estimate).
  double uncertainty;
};
struct PhaseVelocityCurve {
  std::vector<PhaseVelocityPoint> points;  // the high-coherence band only, ascending frequency
  double bulk_delay = 0.0;                 // s, tau_0
};
PhaseVelocityCurve phase_velocity(std::span<const double> source, std::span<const double> receiver,
                                  double dt, double distance, const PhaseVelocityOptions& = {});

}  // namespace grainwave::signal
