#pragma once
// RAII wrappers over FFTW3 real-to-complex / complex-to-real plans.
//
// Conventions (FFTW's): forward X_k = sum_n x_n exp(-2 pi i k n / N); the inverse is normalised
// here (divided by N), so inverse(forward(x)) == x. A delay tau multiplies X by exp(-i w tau).
//
// Thread safety: FFTW's planner (plan creation and destruction, wisdom) is not thread-safe; every
// such call here is serialised by one mutex. Executing a plan is thread-safe, but each RealFft
// owns its buffers, so one RealFft object must be used by one thread at a time.
#include <complex>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace grainwave::signal {

using Complex = std::complex<double>;

// Smallest size >= n whose only prime factors are 2, 3, 5 and 7 (FFTW's fast sizes).
std::size_t next_fast_size(std::size_t n);

enum class PlanRigor { estimate, measure };

// A reusable pair of r2c / c2r plans of one size N, with its own aligned buffers.
class RealFft {
 public:
  explicit RealFft(std::size_t size, PlanRigor rigor = PlanRigor::estimate);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;
  RealFft(RealFft&& other) noexcept;
  RealFft& operator=(RealFft&& other) noexcept;

  std::size_t size() const { return size_; }
  std::size_t spectrum_size() const { return size_ / 2 + 1; }

  // Spectrum of x zero-padded to size() (x.size() must not exceed size()).
  std::vector<Complex> forward(std::span<const double> x);
  // Real series of length size() whose spectrum is X (X.size() == spectrum_size()), / N.
  std::vector<double> inverse(std::span<const Complex> spectrum);

 private:
  void release() noexcept;

  std::size_t size_ = 0;
  double* real_ = nullptr;
  Complex* complex_ = nullptr;
  void* forward_plan_ = nullptr;  // fftw_plan, kept opaque so callers need not include fftw3.h
  void* inverse_plan_ = nullptr;
};

// Frequency (Hz) of bin k of a size-N transform at sample interval dt.
inline double bin_frequency(std::size_t k, std::size_t size, double dt) {
  return static_cast<double>(k) / (static_cast<double>(size) * dt);
}

// Optional FFTW wisdom (plans remembered across runs). Return false if the file could not be
// read / written; planning then simply proceeds without it.
bool import_wisdom(const std::string& path);
bool export_wisdom(const std::string& path);

}  // namespace grainwave::signal
