// Wall cost of one local strain slice (lab/strain_field.hpp, the paper's Fig 16):
//   grainwave-strain-bench [--particles N] [--nx NX] [--nz NZ] [--radius-mm R] [--repeats K]
// Defaults: the paper's specimen (4509 elements, radii 0.40–0.60 mm, box 12.6 × 12.6 × 25.2 mm,
// porosity ≈ 0.39), a 40 × 80 grid, R = 2.5 mm. Positions are uniform random (seed 1; the fit's
// cost depends on the number of particles per averaging sphere, not on contacts), deformed by a
// shear band so the fit is not trivially affine. Prints each repeat's wall time and the median.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "dem/engine/thread_waiting.hpp"
#include "lab/strain_field.hpp"

GRAINWAVE_BOUNDED_THREAD_SPINNING();

int main(int argc, char** argv) {
  using grainwave::dem::Vec3;
  int particles = 4509, nx = 40, nz = 80, repeats = 5;
  double radius = 2.5e-3;
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "option %s needs a value\n", argv[i]);
      return 2;
    }
    const char* value = argv[i + 1];
    if (key == "--particles")
      particles = std::atoi(value);
    else if (key == "--nx")
      nx = std::atoi(value);
    else if (key == "--nz")
      nz = std::atoi(value);
    else if (key == "--radius-mm")
      radius = std::atof(value) * 1e-3;
    else if (key == "--repeats")
      repeats = std::atoi(value);
    else {
      std::fprintf(stderr,
                   "unknown option %s (allowed: --particles, --nx, --nz, --radius-mm, --repeats)\n",
                   argv[i]);
      return 2;
    }
  }
  if (particles < 1 || repeats < 1) {
    std::fprintf(stderr, "--particles and --repeats must be >= 1\n");
    return 2;
  }
  // The box that holds `particles` spheres of the default radii at porosity 0.39: side a, height
  // 2a.
  const double mean_r3 = (std::pow(0.6e-3, 4) - std::pow(0.4e-3, 4)) / (4 * 0.2e-3);
  const double solid = particles * 4.0 / 3.0 * std::numbers::pi * mean_r3;
  const double side = std::cbrt(solid / (1.0 - 0.39) / 2.0);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0), radii(0.4e-3, 0.6e-3);
  std::vector<Vec3> reference, current;
  std::vector<double> r;
  for (int p = 0; p < particles; ++p) {
    const Vec3 x(side * unit(rng), side * unit(rng), 2 * side * unit(rng));
    reference.push_back(x);
    r.push_back(radii(rng));
    // 1 % axial shortening plus a 30° band of slip 0.1 mm.
    Vec3 y = x;
    y.z() -= 0.01 * x.z();
    if (x.z() > side + (x.x() - 0.5 * side) * std::tan(std::numbers::pi / 6)) y.x() += 1e-4;
    current.push_back(y);
  }
  grainwave::dem::Box box;
  box.lo = Vec3::Zero();
  box.hi = Vec3(side, side, 2 * side);
  try {
    const grainwave::lab::StrainSliceOptions options =
        grainwave::lab::zox_mid_slice(box, nx, nz, radius);
    std::vector<double> seconds;
    double mean_count = 0.0;
    for (int k = 0; k < repeats; ++k) {
      const auto start = std::chrono::steady_clock::now();
      const grainwave::lab::StrainSlice slice =
          grainwave::lab::local_strain_slice(reference, current, r, options);
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      mean_count = 0.0;
      for (const auto& c : slice.cells) mean_count += c.count;
      mean_count /= slice.cells.size();
      std::printf("repeat %d: %.2f ms\n", k, 1e3 * seconds.back());
    }
    std::sort(seconds.begin(), seconds.end());
    std::printf(
        "strain slice: %d particles, box %.2f x %.2f x %.2f mm, grid %d x %d, R %.2f mm, "
        "%.1f particles per cell on average; median %.2f ms over %d repeats (1 thread)\n",
        particles, 1e3 * side, 1e3 * side, 2e3 * side, nx, nz, 1e3 * radius, mean_count,
        1e3 * seconds[seconds.size() / 2], repeats);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 2;
  }
  return 0;
}
