#pragma once
// Strain gauge: the homogeneous strain of the specimen's interior, the DEM's counterpart of strain
// gauges glued on a rock specimen away from its ends.
//
// Why: a flat rigid plate orders the spheres next to it into a looser layer (on the default
// specimen the porosity is 0.39 overall and 0.36 two diameters inside the walls), and that layer
// plus the plate contacts is more compliant than the material. With the former soft plates
// (Hertz–Mindlin at the grains' E) the plates saw ε_v = 0.0079 at 5 MPa hydrostatic against the
// interior's 0.0032; with the stiff default platens the two agree within ~1 % hydrostatically,
// but the waves are picked inside the specimen, so the static moduli compared with them come from
// the same material.
//
// Method: the particles whose reference centre lies at least `margin` inside every plate of the
// reference box are the gauge. Their best-fit affine displacement u(X) ≈ ū + H (X − X̄), by
// volume-weighted least squares on the reference positions (the strain slice's fit, with one
// cell: the whole interior), gives the strain ε = −sym(H), compression positive as the plate
// strains. The description is Lagrangian (the same particles throughout), the sums run in id
// order (bitwise the same for any thread count), and an affine motion returns the plate strain.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "dem/engine/byte_stream_vec3.hpp"
#include "dem/engine/simulation.hpp"

namespace grainwave::lab {

class StrainGauge {
 public:
  StrainGauge() = default;
  // The gauge of `reference` (its present positions and plates): std::invalid_argument if the
  // interior holds fewer than min_particles particles or they do not span three dimensions.
  StrainGauge(const dem::Simulation& reference, double margin, std::size_t min_particles = 50);

  bool empty() const { return ids_.empty(); }
  std::size_t size() const { return ids_.size(); }
  int last_id() const { return ids_.empty() ? -1 : ids_.back(); }  // for checks on a restored gauge
  // The interior's small strain now (compression positive) relative to the reference.
  Eigen::Matrix3d strain(const dem::Simulation& now) const;
  // The normal components ε_xx, ε_yy, ε_zz: what the record keeps beside the plate strains.
  dem::Vec3 normal_strain(const dem::Simulation& now) const { return strain(now).diagonal(); }

  void save(common::ByteWriter& w) const;
  // Throws SnapshotError for corrupt data.
  static StrainGauge load(common::ByteReader& r);

 private:
  void finish();  // X̄ and Y⁻¹ from reference_ and weights_

  std::vector<int> ids_;                    // gauge particles, ascending id
  std::vector<dem::Vec3> reference_;        // their reference centres
  std::vector<double> weights_;             // their volumes (r³; the constant 4π/3 cancels)
  dem::Vec3 centroid_ = dem::Vec3::Zero();  // X̄
  Eigen::Matrix3d inverse_moment_ = Eigen::Matrix3d::Zero();  // Y⁻¹, Y = Σ w (X − X̄)(X − X̄)ᵀ
};

}  // namespace grainwave::lab
