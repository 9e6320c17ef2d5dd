#include "signal/fft.hpp"

#include <fftw3.h>

#include <algorithm>
#include <mutex>
#include <new>
#include <stdexcept>
#include <utility>

namespace grainwave::signal {
namespace {

// FFTW's planner keeps global state; every planner call goes through this lock.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

bool only_small_factors(std::size_t n) {
  for (std::size_t p : {2u, 3u, 5u, 7u}) {
    while (n % p == 0) n /= p;
  }
  return n == 1;
}

}  // namespace

std::size_t next_fast_size(std::size_t n) {
  if (n <= 1) return 1;
  while (!only_small_factors(n)) ++n;
  return n;
}

RealFft::RealFft(std::size_t size, PlanRigor rigor) : size_(size) {
  if (size < 1) throw std::invalid_argument("RealFft: size must be at least 1");
  real_ = static_cast<double*>(fftw_malloc(sizeof(double) * size_));
  complex_ = static_cast<Complex*>(fftw_malloc(sizeof(fftw_complex) * spectrum_size()));
  if (real_ && complex_) {
    // FFTW_MEASURE overwrites the buffers while planning; they are filled before every execute.
    const unsigned flags = rigor == PlanRigor::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
    auto* c = reinterpret_cast<fftw_complex*>(complex_);
    const int n = static_cast<int>(size_);
    std::lock_guard<std::mutex> lock(planner_mutex());
    forward_plan_ = fftw_plan_dft_r2c_1d(n, real_, c, flags);
    inverse_plan_ = fftw_plan_dft_c2r_1d(n, c, real_, flags);
  }
  if (!real_ || !complex_ || !forward_plan_ || !inverse_plan_) {
    release();
    throw std::bad_alloc();
  }
}

RealFft::~RealFft() {
  release();
}

RealFft::RealFft(RealFft&& other) noexcept
    : size_(std::exchange(other.size_, 0)),
      real_(std::exchange(other.real_, nullptr)),
      complex_(std::exchange(other.complex_, nullptr)),
      forward_plan_(std::exchange(other.forward_plan_, nullptr)),
      inverse_plan_(std::exchange(other.inverse_plan_, nullptr)) {}

RealFft& RealFft::operator=(RealFft&& other) noexcept {
  if (this != &other) {
    release();
    size_ = std::exchange(other.size_, 0);
    real_ = std::exchange(other.real_, nullptr);
    complex_ = std::exchange(other.complex_, nullptr);
    forward_plan_ = std::exchange(other.forward_plan_, nullptr);
    inverse_plan_ = std::exchange(other.inverse_plan_, nullptr);
  }
  return *this;
}

void RealFft::release() noexcept {
  if (forward_plan_ || inverse_plan_) {
    std::lock_guard<std::mutex> lock(planner_mutex());
    if (forward_plan_) fftw_destroy_plan(static_cast<fftw_plan>(forward_plan_));
    if (inverse_plan_) fftw_destroy_plan(static_cast<fftw_plan>(inverse_plan_));
  }
  forward_plan_ = inverse_plan_ = nullptr;
  fftw_free(real_);
  fftw_free(complex_);
  real_ = nullptr;
  complex_ = nullptr;
}

std::vector<Complex> RealFft::forward(std::span<const double> x) {
  if (x.size() > size_) throw std::invalid_argument("RealFft::forward: series longer than plan");
  std::copy(x.begin(), x.end(), real_);
  std::fill(real_ + x.size(), real_ + size_, 0.0);
  fftw_execute(static_cast<fftw_plan>(forward_plan_));
  return std::vector<Complex>(complex_, complex_ + spectrum_size());
}

std::vector<double> RealFft::inverse(std::span<const Complex> spectrum) {
  if (spectrum.size() != spectrum_size()) {
    throw std::invalid_argument("RealFft::inverse: spectrum size does not match plan");
  }
  std::copy(spectrum.begin(), spectrum.end(), complex_);
  fftw_execute(static_cast<fftw_plan>(inverse_plan_));  // c2r destroys its input: a copy
  std::vector<double> x(real_, real_ + size_);
  const double scale = 1.0 / static_cast<double>(size_);
  for (double& v : x) v *= scale;
  return x;
}

bool import_wisdom(const std::string& path) {
  std::lock_guard<std::mutex> lock(planner_mutex());
  return fftw_import_wisdom_from_filename(path.c_str()) != 0;
}

bool export_wisdom(const std::string& path) {
  std::lock_guard<std::mutex> lock(planner_mutex());
  return fftw_export_wisdom_to_filename(path.c_str()) != 0;
}

}  // namespace grainwave::signal
