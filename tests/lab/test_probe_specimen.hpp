#pragma once
// A small bonded random specimen for the probe tests and the probe benchmark, built without the
// genesis module: spheres with radii uniform in [0.4, 0.6] mm on a jittered simple-cubic lattice
// of spacing 1 mm (filled x fastest, then y, then z, up to `count` elements), every pair within
// 0.02 mm of touching bonded with the Li–Fjær law at zero force (u_n,p := u_n, docs/theory.md
// §1.5), then confined by six servo plates to `stress` and settled (α = 0.7).
#include <algorithm>
#include <random>
#include <vector>

#include "dem/engine/simulation.hpp"

namespace grainwave::dem::probe_testing {

inline Simulation bonded_specimen(int nx, int ny, int nz, int count, double stress,
                                  int settle_steps, unsigned seed = 7) {
  Model model;
  std::vector<Vec3> positions;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(0.4e-3, 0.6e-3), shift(-0.05e-3, 0.05e-3);
  const double spacing = 1e-3;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (static_cast<int>(positions.size()) >= count) break;
        positions.emplace_back(spacing * (i + 0.5) + shift(rng), spacing * (j + 0.5) + shift(rng),
                               spacing * (k + 0.5) + shift(rng));
        model.radius.push_back(radius(rng));
      }
  model.density.assign(positions.size(), 3310.0);
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (std::size_t p = 0; p < positions.size(); ++p) {
    lo = lo.cwiseMin(positions[p] - Vec3::Constant(model.radius[p]));
    hi = hi.cwiseMax(positions[p] + Vec3::Constant(model.radius[p]));
  }
  model.box.lo = lo;
  model.box.hi = hi;
  model.pair_law = LawChoice<LiFjaerLaw>{};
  LawChoice<LinearLaw> wall;
  wall.params.normal_stiffness = 2e7;
  model.wall_law = wall;
  model.skin = 0.1e-3;
  Simulation sim(std::move(model), positions);
  sim.bond_touching_pairs(0.02e-3);
  for (int w = 0; w < kWallCount; ++w) sim.set_wall_servo(static_cast<Wall>(w), stress, 0.5, 0.05);
  sim.controls().local_damping = 0.7;
  sim.run(settle_steps);
  return sim;
}

}  // namespace grainwave::dem::probe_testing
