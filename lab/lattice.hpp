#pragma once
// Simple-cubic and face-centred-cubic lattices of identical spheres: the exact verification
// cases of docs/theory.md §7.4 (e)–(h) (exact answers in analytic/lattice.hpp).
//
// Sites: cube edge a (SC a = d, FCC a_c = √2 d for the nearest-neighbour distance d), cells
// along x, y, z, the first site at the origin. Every site of a cell is kept, so an FCC block of n
// cells spans (n − ½) a_c and has 2n (100) planes along each axis.
//
// Two ways to load a lattice exactly:
// - AffineLatticeLoading: every site is moved to (I − ε) x0 (compression positive) and the
//   forces are evaluated, no dynamics: the stress of the interior is the affine answer to
//   round-off (static and dynamic moduli from strain increments, docs/theory.md §7.4 (g)).
// - make_linear_lattice_block: a pre-compressed block of linear springs held by six walls, for
//   wave probes (§7.4 (f), (h)); its surface particles can get the density that keeps a plane
//   wave plane (see LinearLatticeBlock::plane_wave_faces).
// SI units; compression positive.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

#include "dem/engine/simulation.hpp"

namespace grainwave::lab {

enum class CubicLattice { simple_cubic, face_centred_cubic };

struct LatticeGeometry {
  CubicLattice type = CubicLattice::face_centred_cubic;
  std::array<int, 3> cells{3, 3, 3};
  double neighbour_distance = 1e-3;  // centre distance d (m); 2R − d is the initial overlap
};

struct Lattice {
  LatticeGeometry geometry;
  double cube_edge = 0.0;                // a (m)
  double site_volume = 0.0;              // volume per site, a³ / (sites per cube)
  std::vector<dem::Vec3> sites;          // by particle id
  std::vector<dem::Vec3> neighbours;     // nearest-neighbour vectors of a site (length d)
  dem::Vec3 extent = dem::Vec3::Zero();  // largest site coordinate along each axis (smallest is 0)

  // Sites at least `depth` (m) inside every face of the sites' bounding box. With depth >= a
  // every nearest neighbour of such a site exists.
  std::vector<std::int32_t> interior(double depth) const;
  // Whether a point lies inside the sites' bounding box along `axis` (round-off tolerant).
  bool inside(const dem::Vec3& point, int axis) const;
};

// Throws std::invalid_argument for non-positive cells or distance.
Lattice make_lattice(const LatticeGeometry& geometry);

// A block of linear springs (normal k_n, tangential k_t, no slip) pre-compressed by the overlap
// 2R − d and held by six frictionless linear walls whose overlaps carry the force of the
// neighbours a face particle lacks. Interior and face particles start in equilibrium; edge and
// corner particles do not (a neighbour beyond one face also pushed along the other face, which
// no wall replaces), so settle the block before a probe.
struct LinearLatticeBlock {
  double radius = 0.5e-3;
  double density = 3310.0;  // ρ_s (kg/m³)
  double normal_stiffness = 1e7;
  double shear_stiffness = 3e6;
  double friction_coefficient = 10.0;  // large: no slip at wave amplitudes
  double wall_stiffness_factor = 1.0;  // k_wall / k_n
  double skin_factor = 0.2;            // Verlet skin / R
  // Surface density correction for a plane wave along `propagation_axis` polarized along
  // `polarization`: a particle on a lateral face (axes marked here) lacks some of its next-plane
  // neighbours, so it would move slower than the interior and bend the wave front; it gets the
  // density ρ_s × (its share of the plane-wave stiffness Σ_j k_n n_j,pol² + k_t (1 − n_j,pol²)
  // over the next-plane neighbours it has), which keeps its acceleration equal to the interior's.
  int propagation_axis = 0;
  int polarization = 0;
  std::array<bool, 3> plane_wave_faces{false, false, false};
};

dem::Simulation make_linear_lattice_block(const Lattice& lattice, const LinearLatticeBlock& block);

// Prescribed homogeneous strain of a lattice simulation (no walls needed, nothing integrated).
class AffineLatticeLoading {
 public:
  // Sets a fixed time step Δt on `sim` (the shear increments of a move are v Δt). `sim` must
  // hold the lattice's sites by id; interior: the sites whose stress is measured.
  AffineLatticeLoading(dem::Simulation& sim, const Lattice& lattice,
                       std::vector<std::int32_t> interior, double timestep = 1e-7);
  // Moves every site to (I − ε) x0 with the velocity of that move over one Δt (spins 0),
  // evaluates the forces and returns the Love–Weber stress of the interior over its current
  // volume (compression positive).
  Eigen::Matrix3d stress_at(const Eigen::Matrix3d& strain);
  // Hydrostatic shorthand: ε = e I; returns the mean stress.
  double pressure_at(double linear_strain);
  const Eigen::Matrix3d& strain() const { return strain_; }
  const std::vector<std::int32_t>& interior() const { return interior_; }

 private:
  dem::Simulation& sim_;
  const Lattice& lattice_;
  std::vector<std::int32_t> interior_;
  double timestep_;
  Eigen::Matrix3d strain_ = Eigen::Matrix3d::Zero();
};

}  // namespace grainwave::lab
