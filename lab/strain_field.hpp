#pragma once
// Local strain field in a slice through the specimen (Li & Fjær 2012, Fig 16: the volumetric
// strain in a slice through the ZOX plane, where localisation shows at failure).
//
// Method: at each grid point g the particles of the slab near g give a best-fit local affine
// displacement field u(X) ≈ ū + H (X − X̄), H = ∇₀u, by weighted least squares on the reference
// positions X (Falk & Langer 1998, Phys Rev E 57:7192, the "D²_min" fit; the weighted form is
// Zimmerman, Bammann & Gao 2009, Int J Solids Struct 46:238):
//
//   X̄ = Σ w X / Σ w,   ū = Σ w u / Σ w,
//   Y = Σ w (X − X̄)(X − X̄)ᵀ,   Z = Σ w (u − ū)(X − X̄)ᵀ,   H = Z Y⁻¹,
//   D²_min = Σ w |u − ū − H (X − X̄)|² / Σ w   (the non-affine residual, m²).
//
// Why this method: it needs no contact network or tessellation (works for broken, dilated or
// rattling material alike); it is exact for any affine displacement field, so a homogeneous test
// returns the plate strain everywhere; and the averaging radius R is one explicit length, the
// resolution of the map. Weights: w = v_p k(|X − g|), v_p the sphere's volume (each sphere stands
// for its share of the solid) and k the kernel — Gaussian with σ = R/2 truncated at R (smooth maps,
// the default) or a top-hat sphere of radius R. Only particles of the slab |Y − y| ≤
// half_thickness take part. The description is Lagrangian: slab, grid and weights use the
// reference positions, so each cell follows the same material through a run; the material of a
// cell is now at its centre + `displacement` (ParaView: Cell Data to Point Data, Warp By Vector).
//
// Strains, compression positive (the project's convention, as wall_strain()):
//   small strain          ε = −sym(H),  ε_v = tr ε  (the same ε_v as the plate strains' sum)
//   finite strain         E = −½ (FᵀF − I), F = I + H (Green–Lagrange, sign flipped)
//                         ε_v,finite = 1 − det F = (V₀ − V)/V₀ locally
// A cell with fewer than min_particles particles within R, or whose particles do not span three
// dimensions (smallest/largest eigenvalue of Y below min_conditioning), is NaN in every field; its
// count is still reported.
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "dem/engine/simulation.hpp"

namespace grainwave::lab {

enum class StrainKernel { gaussian, top_hat };

// The slice: plane y = y of the reference configuration, a grid of nx × nz cells over
// [x_min, x_max] × [z_min, z_max]; strains are evaluated at the cell centres.
struct StrainSliceOptions {
  double y = 0.0;               // plane of the slice (m)
  double half_thickness = 0.0;  // slab |Y − y| ≤ half_thickness (m)
  double x_min = 0.0, x_max = 0.0;
  double z_min = 0.0, z_max = 0.0;
  int nx = 0, nz = 0;
  double radius = 0.0;  // averaging radius R (m)
  StrainKernel kernel = StrainKernel::gaussian;
  int min_particles = 10;          // at least 4: an affine fit in 3D has 12 unknowns
  double min_conditioning = 1e-3;  // λ_min / λ_max of Y, in [0, 1)

  // Throws std::invalid_argument naming the first bad option.
  void validate() const;
};

// The paper's Fig 16 slice of a specimen in `box`: y at the middle, the grid over the box's x–z
// extent, half-thickness = radius (so the averaging sphere is not cut by the slab).
StrainSliceOptions zox_mid_slice(const dem::Box& box, int nx, int nz, double radius);

struct StrainCell {
  Eigen::Matrix3d strain;           // small strain −sym(H), compression positive
  Eigen::Matrix3d green_lagrange;   // −½(FᵀF − I), compression positive
  double volumetric_strain;         // tr(strain)
  double volumetric_strain_finite;  // 1 − det F
  Eigen::Vector3d displacement;     // fitted u at the cell centre (m)
  double d2min;                     // weighted mean non-affine residual (m²)
  int count;                        // particles within R of the cell centre
};

struct StrainSlice {
  StrainSliceOptions options;
  std::vector<StrainCell> cells;  // cell (i, k) at k·nx + i: x fastest, z rows

  double cell_x(int i) const;  // centre of column i (m)
  double cell_z(int k) const;  // centre of row k (m)
  const StrainCell& at(int i, int k) const { return cells[std::size_t(k) * options.nx + i]; }
};

// The core: reference and current positions and radii by particle id. Throws
// std::invalid_argument for bad options or mismatched / non-finite / non-positive inputs.
StrainSlice local_strain_slice(const std::vector<dem::Vec3>& reference,
                               const std::vector<dem::Vec3>& current,
                               const std::vector<double>& radii, const StrainSliceOptions& options);

// Positions by particle id (Simulation stores them in a spatially sorted order).
std::vector<dem::Vec3> positions_by_id(const dem::Simulation& simulation);

// The slice between a stored reference (positions by id, e.g. positions_by_id() at the start of
// loading) and the simulation now; radii from the model.
StrainSlice local_strain_slice(const std::vector<dem::Vec3>& reference,
                               const dem::Simulation& current, const StrainSliceOptions& options);
StrainSlice local_strain_slice(const dem::Simulation& reference, const dem::Simulation& current,
                               const StrainSliceOptions& options);

// VTK XML UnstructuredGrid (ASCII) of (nx+1)(nz+1) points in the plane y = options.y and nx·nz
// VTK_QUAD cells with cell data eps_v, eps_v_finite, strain (9-component tensor), green_lagrange,
// displacement, d2min, count. Atomic; std::runtime_error naming the path on failure.
void write_strain_slice_vtu(const StrainSlice& slice, const std::filesystem::path& path);

// Gridded CSV, one header line then nx·nz rows in cell order (k outer, i inner):
// x_m,z_m,eps_v,eps_xx,eps_zz,eps_xz,count,eps_yy,eps_xy,eps_yz,eps_v_finite,d2min_m2
// (NaN cells as "nan"). Atomic; std::runtime_error naming the path on failure.
void write_strain_slice_csv(const StrainSlice& slice, const std::filesystem::path& path);

}  // namespace grainwave::lab
