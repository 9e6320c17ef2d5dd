#pragma once
// Small builders shared by the engine tests.
#include <random>
#include <vector>

#include "dem/engine/simulation.hpp"

namespace grainwave::dem::testing {

// Spheres on a jittered simple-cubic lattice of n³ sites, spacing `spacing`, radii uniform in
// [r_min, r_max], in a box that just holds them (walls `wall_gap` outside the outermost spheres).
struct Pack {
  Model model;
  std::vector<Vec3> positions;
};

inline Pack jittered_lattice(int n, double spacing, double r_min, double r_max, double jitter,
                             unsigned seed, double wall_gap = 0.0) {
  Pack p;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(r_min, r_max), shift(-jitter, jitter);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        p.positions.emplace_back(spacing * (i + 0.5) + shift(rng), spacing * (j + 0.5) + shift(rng),
                                 spacing * (k + 0.5) + shift(rng));
        p.model.radius.push_back(radius(rng));
      }
  p.model.density.assign(p.model.radius.size(), 2650.0);
  p.model.box.lo = Vec3::Constant(-wall_gap);
  p.model.box.hi = Vec3::Constant(n * spacing + wall_gap);
  return p;
}

inline void no_walls(Model& m) {
  m.wall_present.fill(false);
}

}  // namespace grainwave::dem::testing
