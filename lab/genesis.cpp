#include "lab/genesis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace grainwave::lab {

using dem::Box;
using dem::ContactInfo;
using dem::Coordination;
using dem::kWallCount;
using dem::LawChoice;
using dem::LawWithBond;
using dem::LinearLaw;
using dem::Model;
using dem::PairLaw;
using dem::Simulation;
using dem::Vec3;
using dem::Wall;
using dem::WallLaw;

double porosity(const std::vector<double>& radius, const Box& box);

namespace {

// [0, 1) from 53 random bits: the same numbers with every standard library.
double uniform01(std::mt19937_64& rng) {
  return double(rng() >> 11) * 0x1.0p-53;
}

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("genesis: " + what);
}

void validate(const GenesisParams& p) {
  require(p.count >= 2, "count must be >= 2");
  require(p.radius_min > 0.0 && std::isfinite(p.radius_min), "radius_min must be > 0");
  require(p.radius_max >= p.radius_min && std::isfinite(p.radius_max),
          "radius_max must be >= radius_min");
  require(p.porosity > 0.0 && p.porosity < 1.0, "porosity must be in (0, 1)");
  require(p.aspect > 0.0, "aspect must be > 0");
  require(p.density > 0.0, "density must be > 0");
  require(p.stress > 0.0, "stress must be > 0");
  require(p.compaction_stress >= 0.0 && std::isfinite(p.compaction_stress),
          "compaction_stress must be >= 0");
  require(p.timestep_scale >= 1.0 && p.timestep_scale <= 4.0, "timestep_scale must be in [1, 4]");
  require(p.normal_stiffness > 0.0, "normal_stiffness must be > 0");
  require(p.shear_ratio >= 0.0, "shear_ratio must be >= 0");
  require(p.friction >= 0.0, "friction must be >= 0");
  require(p.friction_step > 0.0 && p.friction_step < 1.0, "friction_step must be in (0, 1)");
  require(p.porosity_band > 0.0, "porosity_band must be > 0");
  require(p.initial_radius_factor > 0.0 && p.initial_radius_factor <= 1.0,
          "initial_radius_factor must be in (0, 1]");
  require(p.expansion_stages >= 1, "expansion_stages must be >= 1");
  require(p.expansion_solid_fraction > 0.0 && p.expansion_solid_fraction < 0.6,
          "expansion_solid_fraction must be in (0, 0.6)");
  require(p.local_damping >= 0.0 && p.local_damping < 1.0, "local_damping must be in [0, 1)");
  require(p.unbalanced_force_ratio > 0.0, "unbalanced_force_ratio must be > 0");
  require(p.wall_step_fraction > 0.0, "wall_step_fraction must be > 0");
  require(p.floater_iterations >= 0, "floater_iterations must be >= 0");
  require(p.floater_growth >= 0.0 && p.floater_growth < 0.5, "floater_growth must be in [0, 0.5)");
  require(p.max_steps_per_phase > 0, "max_steps_per_phase must be > 0");
}

Box scaled_box(const Box& box, double factor) {
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  const Vec3 half = 0.5 * factor * (box.hi - box.lo);
  return {centre - half, centre + half};
}

// Random sequential placement without overlap, inside the box, of spheres of the given radii
// (largest first, so that the hardest ones are placed while there is room).
std::vector<Vec3> place_randomly(const std::vector<double>& radius, const Box& box,
                                 std::mt19937_64& rng) {
  const std::size_t n = radius.size();
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const double cell = 2.0 * r_max;
  std::array<int, 3> cells{};
  for (int a = 0; a < 3; ++a)
    cells[a] = std::max(1, static_cast<int>((box.hi[a] - box.lo[a]) / cell));
  auto cell_of = [&](const Vec3& x, int a) {
    const double t = (x[a] - box.lo[a]) / (box.hi[a] - box.lo[a]);
    return std::clamp(static_cast<int>(t * cells[a]), 0, cells[a] - 1);
  };
  std::unordered_map<long, std::vector<std::int32_t>> grid;
  auto key = [&](int i, int j, int k) { return (long(i) * cells[1] + j) * cells[2] + k; };
  std::vector<std::int32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::int32_t>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return radius[a] > radius[b]; });
  std::vector<Vec3> position(n, Vec3::Zero());
  for (std::int32_t id : order) {
    const double r = radius[id];
    bool placed = false;
    for (int attempt = 0; attempt < 20000 && !placed; ++attempt) {
      Vec3 x;
      for (int a = 0; a < 3; ++a)
        x[a] = box.lo[a] + r + uniform01(rng) * (box.hi[a] - box.lo[a] - 2.0 * r);
      const int ci = cell_of(x, 0), cj = cell_of(x, 1), ck = cell_of(x, 2);
      bool free = true;
      for (int i = std::max(0, ci - 1); free && i <= std::min(cells[0] - 1, ci + 1); ++i)
        for (int j = std::max(0, cj - 1); free && j <= std::min(cells[1] - 1, cj + 1); ++j)
          for (int k = std::max(0, ck - 1); free && k <= std::min(cells[2] - 1, ck + 1); ++k) {
            const auto it = grid.find(key(i, j, k));
            if (it == grid.end()) continue;
            for (std::int32_t other : it->second)
              if ((position[other] - x).norm() < r + radius[other]) {
                free = false;
                break;
              }
          }
      if (free) {
        position[id] = x;
        grid[key(ci, cj, ck)].push_back(id);
        placed = true;
      }
    }
    if (!placed)
      throw std::runtime_error("genesis: random placement found no room for particle " +
                               std::to_string(id) + " (lower initial_radius_factor)");
  }
  return position;
}

std::vector<Vec3> positions_of(const Simulation& sim) {
  std::vector<Vec3> x(sim.size());
  for (std::size_t id = 0; id < sim.size(); ++id) x[id] = sim.position(static_cast<int>(id));
  return x;
}

Simulation linear_simulation(const std::vector<double>& radius, const std::vector<Vec3>& position,
                             const Box& box, double friction, const GenesisParams& p) {
  Model model;
  model.radius = radius;
  model.density.assign(radius.size(), p.density);
  model.box = box;
  LawChoice<LinearLaw> law;
  law.params.normal_stiffness = p.normal_stiffness;
  law.params.shear_stiffness = p.shear_ratio * p.normal_stiffness;
  law.params.friction_coefficient = friction;
  model.pair_law = law;
  LawChoice<LinearLaw> wall;  // frictionless vessel
  wall.params.normal_stiffness = p.normal_stiffness;
  model.wall_law = wall;
  model.size_for_wall_onset = false;  // the vessel is as stiff as the packing's contacts
  model.skin = 0.25 * p.radius_min;
  Simulation sim(std::move(model), position);
  sim.set_threads(p.threads);
  sim.controls().local_damping = p.local_damping;
  sim.controls().track_energy = false;
  if (p.timestep_scale > 1.0) {
    // Density scaling (docs/theory.md §7.3): equilibrium does not depend on the masses. The step is
    // a multiple of the engine's starting estimate for the lightest sphere with six contacts.
    const double r_min = *std::min_element(radius.begin(), radius.end());
    const double m_min = p.density * sphere_volume(r_min);
    const double k = std::max(1.0, p.shear_ratio) * p.normal_stiffness;
    sim.controls().density_scaling = true;
    sim.controls().scaled_timestep =
        p.timestep_scale * sim.controls().timestep_safety * std::sqrt(2.0 * m_min / (6.0 * k));
  }
  return sim;
}

// Servo all six walls to σ_0 until every wall is within 1 % of it and the unbalanced-force ratio
// is below the criterion. Returns the steps taken.
std::int64_t equilibrate(Simulation& sim, const GenesisParams& p, const std::string& phase,
                         double stress) {
  const double dt = sim.timestep();
  const double cap = p.wall_step_fraction * p.radius_min / dt;
  for (int w = 0; w < kWallCount; ++w) sim.set_wall_servo(static_cast<Wall>(w), stress, 0.5, cap);
  const std::int64_t start = sim.step_count();
  const int check = 100;
  double worst = 0.0, ratio = 0.0;
  const int report_every = 20000;
  while (sim.step_count() - start < p.max_steps_per_phase) {
    sim.run(check);
    if (p.progress && (sim.step_count() - start) % report_every == 0) {
      double w = 0.0;
      for (int k = 0; k < kWallCount; ++k)
        w = std::max(w, std::abs(sim.wall_stress(static_cast<Wall>(k)) - stress) / stress);
      std::ostringstream os;
      os << "genesis: " << phase << ": " << sim.step_count() - start << " steps, worst wall error "
         << w * 100 << " %, unbalanced-force ratio " << sim.unbalanced_force_ratio()
         << ", porosity " << porosity(sim.model().radius, sim.wall_box());
      p.progress(os.str());
    }
    worst = 0.0;
    for (int w = 0; w < kWallCount; ++w)
      worst = std::max(worst, std::abs(sim.wall_stress(static_cast<Wall>(w)) - stress) / stress);
    if (worst > 0.01) continue;
    ratio = sim.unbalanced_force_ratio();
    if (ratio < p.unbalanced_force_ratio) {
      if (p.progress) {
        std::ostringstream os;
        os << "genesis: " << phase << " done in " << sim.step_count() - start << " steps, porosity "
           << porosity(sim.model().radius, sim.wall_box()) << ", unbalanced-force ratio " << ratio;
        p.progress(os.str());
      }
      return sim.step_count() - start;
    }
  }
  std::ostringstream os;
  os << "genesis: " << phase << " did not reach equilibrium in " << p.max_steps_per_phase
     << " steps (worst wall stress error " << worst * 100 << " %, unbalanced-force ratio " << ratio
     << ")";
  throw std::runtime_error(os.str());
}

// Enlarges each floater just enough to touch the neighbours (spheres or walls) it lacks for
// three load-bearing contacts, by the gap to the k-th nearest surface not yet in contact plus the
// mean overlap of the loaded pair contacts (so the new contacts carry a typical force), but by at
// most max_growth × its radius. A fixed growth per iteration (P&C's recipe) leaves most
// floaters floating: their cages are wider than a few per cent of a radius. Returns how many hit
// the limit.
int grow_floaters(const Simulation& sim, const std::vector<std::int32_t>& floating,
                  double max_growth, std::vector<double>& radius) {
  const std::vector<Vec3> x = positions_of(sim);
  const Box box = sim.wall_box();
  std::vector<int> loaded(sim.size(), 0);
  double overlap_sum = 0.0;
  int pairs = 0;
  for (const ContactInfo& c : sim.contacts()) {
    if (!(c.force_on_j.squaredNorm() > 0.0)) continue;
    ++loaded[c.id_i];
    if (c.id_j >= 0) {
      ++loaded[c.id_j];
      overlap_sum += c.overlap;
      ++pairs;
    }
  }
  const double margin = pairs > 0 ? overlap_sum / pairs : 0.0;
  const std::vector<double> before = radius;
  int capped = 0;
  std::vector<double> gaps;
  for (std::int32_t id : floating) {
    const int missing = 4 - loaded[id];
    if (missing <= 0) continue;
    gaps.clear();
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (static_cast<std::int32_t>(j) == id) continue;
      const double gap = (x[j] - x[id]).norm() - before[id] - before[j];
      if (gap > 0.0) gaps.push_back(gap);
    }
    for (int a = 0; a < 3; ++a) {
      gaps.push_back(x[id][a] - before[id] - box.lo[a]);
      gaps.push_back(box.hi[a] - x[id][a] - before[id]);
    }
    std::erase_if(gaps, [](double g) { return !(g > 0.0); });
    if (gaps.size() < static_cast<std::size_t>(missing)) continue;
    std::nth_element(gaps.begin(), gaps.begin() + (missing - 1), gaps.end());
    const double growth = gaps[missing - 1] + margin;
    const double limit = max_growth * before[id];
    if (growth > limit) ++capped;
    radius[id] = before[id] + std::min(growth, limit);
  }
  return capped;
}

}  // namespace

Vec3 specimen_size(int count, double radius_min, double radius_max, double porosity,
                   double aspect) {
  const double mean_r3 =
      radius_max > radius_min
          ? (std::pow(radius_max, 4) - std::pow(radius_min, 4)) / (4.0 * (radius_max - radius_min))
          : radius_min * radius_min * radius_min;
  const double solid = count * 4.0 / 3.0 * std::numbers::pi * mean_r3;
  const double lateral = std::cbrt(solid / ((1.0 - porosity) * aspect));
  return {lateral, lateral, aspect * lateral};
}

double porosity(const std::vector<double>& radius, const Box& box) {
  double solid = 0.0;
  for (double r : radius) solid += sphere_volume(r);
  return 1.0 - solid / (box.hi - box.lo).prod();
}

std::vector<std::int32_t> floaters(const Simulation& sim, int min_contacts) {
  std::vector<int> count(sim.size(), 0);
  for (const ContactInfo& c : sim.contacts()) {
    if (!(c.force_on_j.squaredNorm() > 0.0)) continue;
    ++count[c.id_i];
    if (c.id_j >= 0) ++count[c.id_j];
  }
  std::vector<std::int32_t> out;
  for (std::size_t id = 0; id < count.size(); ++id)
    if (count[id] < min_contacts) out.push_back(static_cast<std::int32_t>(id));
  return out;
}

std::string genesis_description(const GenesisParams& g) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "genesis-v2 count=%d r=[%.17g,%.17g] porosity=%.17g aspect=%.17g density=%.17g "
                "seed=%llu stress=%.17g compaction=%.17g kn=%.17g shear_ratio=%.17g "
                "friction=%.17g tune=%d step=%.17g band=%.17g r0=%.17g stages=%d fexp=%.17g "
                "damping=%.17g dt_scale=%.17g ufr=%.17g wall=%.17g floaters=%d growth=%.17g",
                g.count, g.radius_min, g.radius_max, g.porosity, g.aspect, g.density,
                static_cast<unsigned long long>(g.seed), g.stress, g.compaction_stress,
                g.normal_stiffness, g.shear_ratio, g.friction, g.tune_friction ? 1 : 0,
                g.friction_step, g.porosity_band, g.initial_radius_factor, g.expansion_stages,
                g.expansion_solid_fraction, g.local_damping, g.timestep_scale,
                g.unbalanced_force_ratio, g.wall_step_fraction, g.floater_iterations,
                g.floater_growth);
  return buf;
}

Specimen generate_specimen(const GenesisParams& p) {
  validate(p);
  std::mt19937_64 rng(p.seed);
  std::vector<double> radius(p.count);
  for (double& r : radius) r = p.radius_min + uniform01(rng) * (p.radius_max - p.radius_min);

  const Vec3 size = specimen_size(p.count, p.radius_min, p.radius_max, p.porosity, p.aspect);
  const Box target{Vec3::Zero(), size};
  // The expansion box: the target box enlarged so that the full radii fill only
  // expansion_solid_fraction of it (unjammed); the servo then closes it to σ_0.
  const double solid_fraction = 1.0 - p.porosity;
  const double enlarge = std::max(1.0, std::cbrt(solid_fraction / p.expansion_solid_fraction));
  const Box vessel = scaled_box(target, enlarge);

  // Placement at reduced size, then radius expansion in stages with fixed walls.
  std::vector<double> reduced(radius);
  for (double& r : reduced) r *= p.initial_radius_factor;
  std::vector<Vec3> position = place_randomly(reduced, vessel, rng);
  GenesisStats stats;
  for (int stage = 1; stage <= p.expansion_stages; ++stage) {
    const double factor = p.initial_radius_factor +
                          (1.0 - p.initial_radius_factor) * double(stage) / p.expansion_stages;
    std::vector<double> grown(radius);
    for (double& r : grown) r *= factor;
    Simulation sim = linear_simulation(grown, position, vessel, 0.0, p);
    sim.run(1000);
    stats.expansion_steps += sim.step_count();
    position = positions_of(sim);
    if (p.progress) {
      std::ostringstream os;
      os << "genesis: expansion stage " << stage << "/" << p.expansion_stages << " (radius factor "
         << factor << ") done in " << sim.step_count() << " steps, unbalanced-force ratio "
         << sim.unbalanced_force_ratio() << ", dt " << sim.timestep();
      p.progress(os.str());
    }
  }

  // σ_0 by servo, then friction tuning towards the target porosity.
  double friction = p.friction;
  Simulation sim = linear_simulation(radius, position, vessel, friction, p);
  // Jamming first is for the frictionless packing's creep; a frictional one jams at σ_0 at once,
  // and compacting it would undo the porosity that friction tuning controls.
  if (p.compaction_stress > p.stress && friction == 0.0)
    stats.compaction_steps = equilibrate(sim, p, "compaction", p.compaction_stress);
  stats.isotropic_stress_steps = equilibrate(sim, p, "installing the isotropic stress", p.stress);
  while (p.tune_friction && friction > 0.0 &&
         porosity(radius, sim.wall_box()) > p.porosity + p.porosity_band) {
    friction *= p.friction_step;
    if (friction < 0.01) friction = 0.0;
    const Box walls = sim.wall_box();
    sim = linear_simulation(radius, positions_of(sim), walls, friction, p);
    stats.friction_tuning_steps += equilibrate(sim, p, "friction tuning", p.stress);
  }

  // Floater reduction.
  std::vector<std::int32_t> floating = floaters(sim);
  stats.floaters_before_reduction = static_cast<int>(floating.size());
  for (int iteration = 0; iteration < p.floater_iterations && !floating.empty(); ++iteration) {
    const int capped = grow_floaters(sim, floating, p.floater_growth, radius);
    if (p.progress)
      p.progress("genesis: " + std::to_string(floating.size()) + " floaters grown to touch (" +
                 std::to_string(capped) + " of them by the largest growth)");
    const Box walls = sim.wall_box();
    sim = linear_simulation(radius, positions_of(sim), walls, friction, p);
    stats.floater_steps += equilibrate(sim, p, "floater reduction", p.stress);
    const std::size_t before = floating.size();
    floating = floaters(sim);
    if (p.progress)
      p.progress("genesis: floaters " + std::to_string(before) + " -> " +
                 std::to_string(floating.size()));
  }

  Specimen out;
  out.radius = radius;
  out.position = positions_of(sim);
  out.density = p.density;
  out.box = sim.wall_box();
  const Coordination z = sim.coordination(2);
  stats.porosity = porosity(radius, out.box);
  stats.coordination = z.mean;
  stats.mechanical_coordination = z.mechanical;
  stats.floaters = static_cast<int>(floating.size());
  stats.locked_in_stress = sim.love_weber_stress().trace() / 3.0;
  for (int a = 0; a < 3; ++a) stats.wall_stress[a] = sim.wall_stresses()[a];
  stats.unbalanced_force_ratio = sim.unbalanced_force_ratio();
  stats.friction_used = friction;
  stats.steps = stats.expansion_steps + stats.compaction_steps + stats.isotropic_stress_steps +
                stats.friction_tuning_steps + stats.floater_steps;
  stats.size = out.box.hi - out.box.lo;
  out.stats = stats;
  return out;
}

namespace {

// The walls just touching the outermost spheres, with a hair of clearance (1e-9 r_min) so that
// rounding leaves no wall overlap at all.
Box touching_box(const Specimen& specimen) {
  Box touching{Vec3::Constant(std::numeric_limits<double>::infinity()),
               Vec3::Constant(-std::numeric_limits<double>::infinity())};
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < specimen.radius.size(); ++i) {
    const double r = specimen.radius[i];
    touching.lo = touching.lo.cwiseMin(specimen.position[i] - Vec3::Constant(r));
    touching.hi = touching.hi.cwiseMax(specimen.position[i] + Vec3::Constant(r));
    r_min = std::min(r_min, r);
  }
  touching.lo -= Vec3::Constant(1e-9 * r_min);
  touching.hi += Vec3::Constant(1e-9 * r_min);
  return touching;
}

void check_motion_sizes(const Specimen& specimen) {
  const std::size_t n = specimen.radius.size();
  if (!specimen.velocity.empty() && specimen.velocity.size() != n)
    throw std::invalid_argument(
        "make_bonded_simulation: " + std::to_string(specimen.velocity.size()) + " velocities for " +
        std::to_string(n) + " spheres");
  if (!specimen.spin.empty() && specimen.spin.size() != n)
    throw std::invalid_argument("make_bonded_simulation: " + std::to_string(specimen.spin.size()) +
                                " spins for " + std::to_string(n) + " spheres");
}

}  // namespace

Simulation make_bonded_simulation(const Specimen& specimen, const PairLaw& pair_law,
                                  const WallLaw& wall_law, double gap_tolerance, int* bonds,
                                  double skin) {
  if (specimen.radius.empty() || specimen.radius.size() != specimen.position.size())
    throw std::invalid_argument("make_bonded_simulation: specimen has " +
                                std::to_string(specimen.radius.size()) + " radii and " +
                                std::to_string(specimen.position.size()) + " positions");
  check_motion_sizes(specimen);
  const bool on_box = specimen.platens == PlatenPlacement::box;
  Model model;
  model.radius = specimen.radius;
  model.density.assign(specimen.radius.size(), specimen.density);
  model.box = on_box ? specimen.box : touching_box(specimen);
  const double r_min = *std::min_element(specimen.radius.begin(), specimen.radius.end());
  model.pair_law = pair_law;
  model.wall_law = wall_law;
  model.skin = skin > 0.0 ? skin : 0.25 * r_min;
  if (!(gap_tolerance < model.skin))
    throw std::invalid_argument("make_bonded_simulation: gap tolerance must be below the skin");
  Simulation sim(std::move(model), specimen.position);
  for (std::size_t i = 0; i < specimen.velocity.size(); ++i)
    sim.set_velocity(static_cast<int>(i), specimen.velocity[i]);
  for (std::size_t i = 0; i < specimen.spin.size(); ++i)
    sim.set_spin(static_cast<int>(i), specimen.spin[i]);
  const bool bondable = std::visit(
      [](const auto& choice) { return LawWithBond<typename std::decay_t<decltype(choice)>::Law>; },
      pair_law);
  const bool bonding = bondable && gap_tolerance >= 0.0;
  if (bonding && on_box)
    throw std::invalid_argument(
        "make_bonded_simulation: pairs bonded at zero force cannot carry the load of platens on "
        "the box; place the platens touching the spheres, or leave the pairs unbonded");
  const int n = bonding ? sim.bond_touching_pairs(gap_tolerance) : 0;
  if (bonds) *bonds = n;
  if (on_box) sim.evaluate_forces();  // the plates carry the imported overlaps from step 0
  return sim;
}

}  // namespace grainwave::lab
