#include "lab/elastic_stiffness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "common/nan.hpp"
#include "lab/probe.hpp"
#include "lab/probe_support.hpp"
#include "lab/strain_gauge.hpp"

namespace grainwave::lab {

using dem::Box;
using dem::ContactInfo;
using dem::Controls;
using dem::kWallCount;
using dem::Simulation;
using dem::Snapshot;
using dem::Vec3;
using dem::Wall;
namespace {

// Voigt index of each shear component: (b, c) of 3 + k is the pair of axes other than k.
constexpr std::array<std::array<int, 2>, 3> kShearAxes{{{1, 2}, {0, 2}, {0, 1}}};
// The gauge's least-squares fit needs a few dozen elements to average out non-affine motion.
constexpr std::size_t kMinInteriorParticles = 20;

// The axis wall w bounds, and whether it is that axis's high side (dem/engine/simulation.hpp's
// Wall).
int wall_axis(Wall w) {
  return static_cast<int>(w) / 2;
}
bool wall_is_max(Wall w) {
  return static_cast<int>(w) % 2 == 1;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("elastic_stiffness: " + what);
}

// Fraction of the segment p → q inside the box (Liang–Barsky clipping).
double fraction_inside(const Vec3& p, const Vec3& q, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double d = q[a] - p[a];
    if (d == 0.0) {
      if (p[a] < box.lo[a] || p[a] > box.hi[a]) return 0.0;
      continue;
    }
    double ta = (box.lo[a] - p[a]) / d, tb = (box.hi[a] - p[a]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t1 <= t0) return 0.0;
  }
  return t1 - t0;
}

// Love–Weber stress of a region: (1/V) Σ_c w_c l_c ⊗ f_c over the pair and wall contacts, l_c the
// branch vector (centre to centre, or centre to the wall contact point), f_c the force on its
// far end and w_c the fraction of l_c inside the region. Compression positive, symmetric part.
Eigen::Matrix3d region_stress(const Simulation& sim, const Box& region) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (const ContactInfo& c : sim.contacts()) {
    const Vec3 xi = sim.position(c.id_i);
    const Vec3 xj = c.id_j >= 0 ? sim.position(c.id_j) : c.point;
    const double w = fraction_inside(xi, xj, region);
    if (w > 0.0) s.noalias() += w * (xj - xi) * c.force_on_j.transpose();
  }
  const double volume = (region.hi - region.lo).prod();
  return 0.5 * (s + s.transpose()) / volume;
}

// Mean |F| over the contacts (pairs and walls): the scale of the unbalanced-force ratio.
double mean_contact_force(const Simulation& sim) {
  double sum = 0.0;
  int n = 0;
  for (const ContactInfo& c : sim.contacts()) {
    sum += c.force_on_j.norm();
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

struct Partition {
  Box region;                                 // the interior region (box shrunk by the layer)
  std::vector<std::int32_t> interior, layer;  // free and clamped elements, ascending id
};

// The elements whose centres lie at least `depth` inside every plate are free (the rule of the
// strain gauge, so both see the same elements); the others form the clamped boundary layer.
Partition partition(const Simulation& sim, double depth) {
  Partition p;
  const Box box = sim.wall_box();
  p.region = {box.lo + Vec3::Constant(depth), box.hi - Vec3::Constant(depth)};
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    const Vec3 x = sim.position(id);
    const bool inside =
        ((x - box.lo).array() >= depth).all() && ((box.hi - x).array() >= depth).all();
    (inside ? p.interior : p.layer).push_back(id);
  }
  return p;
}

// Why a partition cannot carry the tests; empty if it can.
std::string partition_problem(const Partition& p, double depth) {
  if (!((p.region.hi - p.region.lo).array() > 0.0).all())
    return "the boundary layer (" + std::to_string(depth) + " m) leaves no interior";
  if (p.interior.size() < kMinInteriorParticles)
    return "the interior holds " + std::to_string(p.interior.size()) + " elements, at least " +
           std::to_string(kMinInteriorParticles) + " are needed";
  if (p.layer.empty()) return "the boundary layer holds no element";
  return {};
}

double layer_depth(const Simulation& sim, const StiffnessOptions& o) {
  return o.boundary_layer > 0.0 ? o.boundary_layer : 1.5 * mean_diameter(sim);
}

// `steps` steps with the boundary layer's spins held at zero (its translation is prescribed).
void advance(Simulation& sim, const Partition& part, int steps) {
  for (int s = 0; s < steps; ++s) {
    sim.step();
    for (std::int32_t id : part.layer) sim.set_spin(id, Vec3::Zero());
  }
}

struct Relaxation {
  int steps = 0;
  double force_ratio = 0.0;
};

// Local-damping relaxation at the Δt already set, until the free elements' mean unbalanced force
// over the contact scale is at most the target (checked every 10 steps). The boundary layer's
// translation is prescribed (zero velocity) and its spins are held at zero (advance()), so that
// the layer is affine in every degree of freedom: free spins of a layer whose outer elements
// lack neighbours (and feel only frictionless plates) turn under the shear tractions of the test
// and pass that surface effect on to the interior (0.3 % of γ on the FCC lattice).
Relaxation relax_interior(Simulation& sim, const Partition& part, double contact_force,
                          const StiffnessOptions& o) {
  Relaxation out;
  while (out.steps < o.relax_max_steps) {
    advance(sim, part, 10);
    out.steps += 10;
    double sum = 0.0;
    for (std::int32_t id : part.interior) sum += sim.force(id).norm();
    out.force_ratio =
        contact_force > 0.0 ? sum / double(part.interior.size()) / contact_force : 0.0;
    if (out.steps >= o.relax_min_steps && out.force_ratio <= o.relax_force_ratio) break;
  }
  return out;
}

// The displacement gradient H of test k (u = H (x − centre)): compression ε for a normal test,
// engineering shear γ = ε (H_bc = H_cb = −ε/2) for a shear test; ε = −sym(H) as the gauge's.
Eigen::Matrix3d test_gradient(int k, double epsilon) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  if (k < 3) {
    h(k, k) = -epsilon;
  } else {
    const auto [b, c] = kShearAxes[k - 3];
    h(b, c) = h(c, b) = -0.5 * epsilon;
  }
  return h;
}

// Moves every element by u = H (x − centre) with the velocity u/Δt for one force evaluation (the
// tangential springs take the shear of the move), then at rest; the plates of the normal
// components follow the affine field during the next step.
void impose_affine(Simulation& sim, const Partition& part, const Eigen::Matrix3d& h, const Box& box,
                   double dt) {
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) {
    const Vec3 u = h * (sim.position(id) - centre);
    sim.set_position(id, sim.position(id) + u);
    sim.set_velocity(id, u / dt);
    sim.set_spin(id, Vec3::Zero());
  }
  sim.evaluate_forces();
  for (int id = 0; id < static_cast<int>(sim.size()); ++id) sim.set_velocity(id, Vec3::Zero());
  for (int w = 0; w < kWallCount; ++w) {
    const Wall wall = static_cast<Wall>(w);
    const int a = wall_axis(wall);
    const double x = wall_is_max(wall) ? box.hi[a] : box.lo[a];
    sim.set_wall_velocity(wall, h(a, a) * (x - centre[a]) / dt);
  }
  advance(sim, part, 1);
  detail::hold_walls(sim);
}

void record_relaxation(ElasticStiffness& out, const Relaxation& r, double target) {
  out.relax_steps += r.steps;
  out.force_ratio = std::max(out.force_ratio, r.force_ratio);
  out.converged = out.converged && r.force_ratio <= target;
}

}  // namespace

Voigt6 voigt_stress(const Eigen::Matrix3d& s) {
  const Eigen::Matrix3d m = 0.5 * (s + s.transpose());
  Voigt6 v;
  v << m(0, 0), m(1, 1), m(2, 2), m(1, 2), m(0, 2), m(0, 1);
  return v;
}

Voigt6 voigt_strain(const Eigen::Matrix3d& e) {
  Voigt6 v;
  v << e(0, 0), e(1, 1), e(2, 2), e(1, 2) + e(2, 1), e(0, 2) + e(2, 0), e(0, 1) + e(1, 0);
  return v;
}

Eigen::Matrix3d strain_from_voigt(const Voigt6& v) {
  Eigen::Matrix3d e;
  e << v[0], 0.5 * v[5], 0.5 * v[4], 0.5 * v[5], v[1], 0.5 * v[3], 0.5 * v[4], 0.5 * v[3], v[2];
  return e;
}

Stiffness6 stiffness_from_increments(const Stiffness6& stresses, const Stiffness6& strains) {
  // C ΔE = ΔΣ  ⇔  ΔEᵀ Cᵀ = ΔΣᵀ.
  const Eigen::FullPivLU<Stiffness6> lu(strains.transpose());
  if (!lu.isInvertible())
    throw std::invalid_argument("elastic_stiffness: the six strain increments are not independent");
  return lu.solve(stresses.transpose()).transpose();
}

ElasticModuli moduli_along(const Stiffness6& c, int a) {
  require(a >= 0 && a <= 2, "axis must be 0, 1 or 2, got " + std::to_string(a));
  ElasticModuli m;
  const int b = (a + 1) % 3, d = (a + 2) % 3;
  m.p_wave = c(a, a);
  // The shear planes containing a are those normal to b and to d: Voigt 3 + b and 3 + d.
  m.shear = 0.5 * (c(3 + b, 3 + b) + c(3 + d, 3 + d));
  m.bulk = c.topLeftCorner<3, 3>().sum() / 9.0;
  const Eigen::FullPivLU<Stiffness6> lu(c);
  if (!lu.isInvertible()) {
    m.young = m.poisson = kNaN;
    return m;
  }
  const Stiffness6 s = lu.inverse();
  m.young = 1.0 / s(a, a);
  m.poisson = -0.5 * (s(b, a) + s(d, a)) / s(a, a);
  return m;
}

std::string elastic_stiffness_unfit(const Simulation& sim, const StiffnessOptions& options) {
  const double depth = layer_depth(sim, options);
  return partition_problem(partition(sim, depth), depth);
}

ElasticModuli ElasticStiffness::along(int axis) const {
  return moduli_along(stiffness, axis);
}

ElasticStiffness elastic_stiffness(Simulation& sim, const StiffnessOptions& o) {
  require(o.strain_increment > 0.0 && o.strain_increment < 1e-2,
          "strain_increment must be in (0, 1e-2)");
  require(o.relax_max_steps >= 10 && o.relax_max_steps >= o.relax_min_steps,
          "relax_max_steps must be >= 10 and >= relax_min_steps");
  require(o.relax_force_ratio > 0.0, "relax_force_ratio must be > 0");
  const double depth = layer_depth(sim, o);
  const Partition part = partition(sim, depth);
  const std::string problem = partition_problem(part, depth);
  require(problem.empty(), problem);
  ElasticStiffness out;
  out.interior_particles = static_cast<int>(part.interior.size());
  out.boundary_particles = static_cast<int>(part.layer.size());
  out.converged = true;

  detail::RestoreGuard guard(sim);
  detail::hold_walls(sim);
  out.plasticity_frozen = o.freeze_plasticity && detail::set_freeze_plasticity(sim, true);
  sim.prescribe_velocity(sim.define_group(part.layer), Vec3::Zero());
  Controls& controls = sim.controls();
  controls.local_damping = o.damping;
  controls.density_scaling = false;
  controls.fixed_timestep = 0.0;
  controls.timestep_interval = 10;  // the true-mass Δt is known right after the masses change
  // The gauge of the partition's instant, so that its elements are exactly the free ones; its
  // strains are differences from the reference below (the fit is linear in the positions).
  const StrainGauge gauge(sim, depth, kMinInteriorParticles);
  for (std::int32_t id : part.layer) sim.set_spin(id, Vec3::Zero());
  advance(sim, part, 10);  // forces at the true masses and Δt before the contact scale is taken
  const double contact_force = mean_contact_force(sim);
  Relaxation settled = relax_interior(sim, part, contact_force, o);
  settled.steps += 10;
  record_relaxation(out, settled, o.relax_force_ratio);
  // The tests run at the reference's true-mass Δt: the affine move's velocity u/Δt needs it.
  const double dt = sim.state().dt;
  controls.fixed_timestep = dt;

  const Snapshot reference = sim.snapshot();
  const Box box = sim.wall_box();
  const Eigen::Matrix3d strain0 = gauge.strain(sim);
  const Eigen::Matrix3d stress0 = region_stress(sim, part.region);
  Stiffness6 stresses, strains;
  for (int k = 0; k < 6; ++k) {
    if (k > 0) sim.restore(reference);
    impose_affine(sim, part, test_gradient(k, o.strain_increment), box, dt);
    record_relaxation(out, relax_interior(sim, part, contact_force, o), o.relax_force_ratio);
    stresses.col(k) = voigt_stress(region_stress(sim, part.region) - stress0);
    strains.col(k) = voigt_strain(gauge.strain(sim) - strain0);
  }
  out.stiffness = stiffness_from_increments(stresses, strains);
  out.asymmetry = (out.stiffness - out.stiffness.transpose()).norm() / out.stiffness.norm();
  return out;  // the guard restores the law and the state of the call
}

}  // namespace grainwave::lab
