#pragma once
// Source wavelets for wave shots and synthetic tests. Each starts at `onset` (s) and lasts
// duration(w); it is zero outside [onset, onset + duration].
//
//   single-cycle sine (the paper's transducer pulse, docs/theory.md §6.7): sin(2 pi f t'),
//                      0 <= t' <= 1/f; first peak at t' = 1/(4f)
//   Hann tone burst:   cos(2 pi f (t' - D/2)) * 0.5 (1 - cos(2 pi t' / D)), D = cycles / f:
//                      symmetric about its centre, where it peaks
//   Ricker:            (1 - 2 (pi f s)^2) exp(-(pi f s)^2), s = t' - 1.5/f; centred 1.5 periods
//                      after the onset (where it is 1e-8 of its peak), peak frequency f,
//                      lasting 3/f
// with t' = t - onset.
#include <cstddef>
#include <vector>

namespace grainwave::signal {

enum class WaveletKind { single_cycle_sine, hann_tone_burst, ricker };

struct Wavelet {
  WaveletKind kind = WaveletKind::single_cycle_sine;
  double frequency = 0.0;  // Hz: the sine / carrier frequency, or the Ricker peak frequency
  double cycles = 3.0;     // tone burst only
  double onset = 0.0;      // s
};

double duration(const Wavelet& w);
double evaluate(const Wavelet& w, double t);
// Samples t = k dt, k = 0 .. count - 1.
std::vector<double> sample(const Wavelet& w, double dt, std::size_t count);
// Time of the wavelet's largest value (the sine: onset + 1/(4f); the Ricker and the tone burst:
// their centre).
double peak_time(const Wavelet& w);

}  // namespace grainwave::signal
