#include "lab/lattice.hpp"

#include <cmath>
#include <stdexcept>

#include "dem/contact/law_registry.hpp"

namespace grainwave::lab {

using dem::LawChoice;
using dem::LinearLaw;
using dem::Model;
using dem::Simulation;
using dem::Vec3;

namespace {

constexpr double kRoundOff = 1e-9;

std::vector<Vec3> cube_basis(CubicLattice type) {
  if (type == CubicLattice::simple_cubic) return {Vec3::Zero()};
  return {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
}

std::vector<Vec3> neighbour_vectors(CubicLattice type, double a) {
  std::vector<Vec3> v;
  if (type == CubicLattice::simple_cubic) {
    for (int axis = 0; axis < 3; ++axis)
      for (int s : {-1, 1}) {
        Vec3 n = Vec3::Zero();
        n[axis] = s * a;
        v.push_back(n);
      }
    return v;
  }
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1}) {
      v.push_back(0.5 * a * Vec3(s1, s2, 0));
      v.push_back(0.5 * a * Vec3(s1, 0, s2));
      v.push_back(0.5 * a * Vec3(0, s1, s2));
    }
  return v;
}

}  // namespace

Lattice make_lattice(const LatticeGeometry& geometry) {
  for (int n : geometry.cells)
    if (n < 1) throw std::invalid_argument("make_lattice: cells must be >= 1 along every axis");
  if (!(geometry.neighbour_distance > 0.0))
    throw std::invalid_argument("make_lattice: neighbour_distance must be > 0");
  Lattice l;
  l.geometry = geometry;
  const bool fcc = geometry.type == CubicLattice::face_centred_cubic;
  const double a = (fcc ? std::sqrt(2.0) : 1.0) * geometry.neighbour_distance;
  const std::vector<Vec3> basis = cube_basis(geometry.type);
  l.cube_edge = a;
  l.site_volume = a * a * a / double(basis.size());
  const auto [nx, ny, nz] = geometry.cells;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const Vec3& b : basis) l.sites.push_back(a * (Vec3(i, j, k) + b));
  const double last = fcc ? 0.5 : 0.0;  // the last site of a cell along an axis
  for (int axis = 0; axis < 3; ++axis) l.extent[axis] = a * (geometry.cells[axis] - 1 + last);
  l.neighbours = neighbour_vectors(geometry.type, a);
  return l;
}

std::vector<std::int32_t> Lattice::interior(double depth) const {
  std::vector<std::int32_t> ids;
  const double tol = kRoundOff * cube_edge;
  for (std::size_t s = 0; s < sites.size(); ++s) {
    bool in = true;
    for (int axis = 0; axis < 3; ++axis)
      in = in && sites[s][axis] >= depth - tol && sites[s][axis] <= extent[axis] - depth + tol;
    if (in) ids.push_back(static_cast<std::int32_t>(s));
  }
  return ids;
}

bool Lattice::inside(const Vec3& point, int axis) const {
  const double tol = kRoundOff * cube_edge;
  return point[axis] >= -tol && point[axis] <= extent[axis] + tol;
}

Simulation make_linear_lattice_block(const Lattice& lattice, const LinearLatticeBlock& block) {
  const double kn = block.normal_stiffness, kt = block.shear_stiffness;
  const int axis = block.propagation_axis, pol = block.polarization;
  if (axis < 0 || axis > 2 || pol < 0 || pol > 2)
    throw std::invalid_argument("make_linear_lattice_block: axes are 0, 1 or 2");
  const double overlap = 2.0 * block.radius - lattice.geometry.neighbour_distance;
  if (!(overlap > 0.0))
    throw std::invalid_argument(
        "make_linear_lattice_block: the neighbour distance must be below 2R (pre-compression)");
  Model model;
  model.radius.assign(lattice.sites.size(), block.radius);
  for (const Vec3& site : lattice.sites) {
    double all = 0.0, present = 0.0;
    for (const Vec3& offset : lattice.neighbours) {
      if (std::abs(offset[axis]) < kRoundOff * lattice.cube_edge) continue;  // same plane
      const Vec3 n = offset.normalized();
      const double w = kn * n[pol] * n[pol] + kt * (1.0 - n[pol] * n[pol]);
      all += w;
      bool missing = false;
      for (int lateral = 0; lateral < 3; ++lateral)
        missing = missing || (lateral != axis && block.plane_wave_faces[lateral] &&
                              !lattice.inside(site + offset, lateral));
      if (!missing) present += w;
    }
    model.density.push_back(block.density * present / all);
  }
  LawChoice<LinearLaw> law;
  law.params.normal_stiffness = kn;
  law.params.shear_stiffness = kt;
  law.params.friction_coefficient = block.friction_coefficient;
  model.pair_law = law;
  LawChoice<LinearLaw> wall;
  wall.params.normal_stiffness = block.wall_stiffness_factor * kn;
  model.wall_law = wall;
  // A face particle lacks the neighbours beyond the face, which pushed it outwards with
  // Σ k_n δ0 n_w; the wall carries that with its own overlap.
  for (int w = 0; w < 3; ++w) {
    double outward = 0.0;
    for (const Vec3& offset : lattice.neighbours)
      if (offset[w] > kRoundOff * lattice.cube_edge)
        outward += kn * overlap * offset.normalized()[w];
    const double wall_overlap = outward / (block.wall_stiffness_factor * kn);
    model.box.lo[w] = -(block.radius - wall_overlap);
    model.box.hi[w] = lattice.extent[w] + block.radius - wall_overlap;
  }
  model.skin = block.skin_factor * block.radius;
  return Simulation(std::move(model), lattice.sites);
}

AffineLatticeLoading::AffineLatticeLoading(Simulation& sim, const Lattice& lattice,
                                           std::vector<std::int32_t> interior, double timestep)
    : sim_(sim), lattice_(lattice), interior_(std::move(interior)), timestep_(timestep) {
  if (sim.size() != lattice.sites.size())
    throw std::invalid_argument("AffineLatticeLoading: the simulation does not hold the lattice");
  if (interior_.empty()) throw std::invalid_argument("AffineLatticeLoading: no interior sites");
  sim_.controls().fixed_timestep = timestep_;
}

Eigen::Matrix3d AffineLatticeLoading::stress_at(const Eigen::Matrix3d& strain) {
  const Eigen::Matrix3d step = strain - strain_;
  for (std::size_t s = 0; s < lattice_.sites.size(); ++s) {
    const int id = static_cast<int>(s);
    const Vec3& x0 = lattice_.sites[s];
    sim_.set_position(id, x0 - strain * x0);
    sim_.set_velocity(id, -(step * x0) / timestep_);
    sim_.set_spin(id, Vec3::Zero());
  }
  strain_ = strain;
  sim_.evaluate_forces();
  const double volume = double(interior_.size()) * lattice_.site_volume *
                        (Eigen::Matrix3d::Identity() - strain).determinant();
  return sim_.love_weber_stress(interior_, volume);
}

double AffineLatticeLoading::pressure_at(double linear_strain) {
  return stress_at(linear_strain * Eigen::Matrix3d::Identity()).trace() / 3.0;
}

}  // namespace grainwave::lab
