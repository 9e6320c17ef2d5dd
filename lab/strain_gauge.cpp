#include "lab/strain_gauge.hpp"

#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace grainwave::lab {

using dem::Box;
using dem::Simulation;
using dem::SnapshotError;
using dem::Vec3;

namespace {
// The smallest over the largest eigenvalue of Y below which the gauge particles do not span 3D.
constexpr double kMinConditioning = 1e-3;
}  // namespace

StrainGauge::StrainGauge(const Simulation& reference, double margin, std::size_t min_particles) {
  if (!(margin >= 0.0)) throw std::invalid_argument("strain gauge: margin must be >= 0");
  const Box box = reference.wall_box();
  const std::vector<double>& radius = reference.model().radius;
  for (int id = 0; id < static_cast<int>(reference.size()); ++id) {
    const Vec3 x = reference.position(id);
    if (((x - box.lo).array() >= margin).all() && ((box.hi - x).array() >= margin).all()) {
      ids_.push_back(id);
      reference_.push_back(x);
      const double r = radius[id];
      weights_.push_back(r * r * r);
    }
  }
  if (ids_.size() < min_particles)
    throw std::invalid_argument("strain gauge: the interior (" + std::to_string(margin * 1e3) +
                                " mm inside every plate) holds " + std::to_string(ids_.size()) +
                                " particles; at least " + std::to_string(min_particles) +
                                " are needed (a larger specimen, or the plate strains)");
  finish();
}

void StrainGauge::finish() {
  double total_weight = 0.0;
  centroid_.setZero();
  for (std::size_t n = 0; n < ids_.size(); ++n) {
    total_weight += weights_[n];
    centroid_ += weights_[n] * reference_[n];
  }
  centroid_ /= total_weight;
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  for (std::size_t n = 0; n < ids_.size(); ++n) {
    const Vec3 dx = reference_[n] - centroid_;
    moment.noalias() += weights_[n] * dx * dx.transpose();
  }
  const Vec3 lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(moment, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(lambda[0] > kMinConditioning * lambda[2]))
    throw std::invalid_argument(
        "strain gauge: the interior particles do not span three dimensions");
  inverse_moment_ = moment.inverse();
}

Eigen::Matrix3d StrainGauge::strain(const Simulation& now) const {
  // Z = Σ w (u − ū)(X − X̄)ᵀ = Σ w u (X − X̄)ᵀ, since Σ w (X − X̄) = 0.
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  for (std::size_t n = 0; n < ids_.size(); ++n) {
    const Vec3 u = now.position(ids_[n]) - reference_[n];
    cross.noalias() += weights_[n] * u * (reference_[n] - centroid_).transpose();
  }
  const Eigen::Matrix3d gradient = cross * inverse_moment_;  // H = Z Y⁻¹
  return -0.5 * (gradient + gradient.transpose());
}

void StrainGauge::save(common::ByteWriter& w) const {
  w.put_size(ids_.size());
  for (std::size_t n = 0; n < ids_.size(); ++n) {
    w.put<std::int32_t>(ids_[n]);
    w.put(reference_[n]);
    w.put(weights_[n]);
  }
}

StrainGauge StrainGauge::load(common::ByteReader& r) {
  StrainGauge g;
  const std::size_t n = r.get_size(4 + sizeof(Vec3) + 8);
  for (std::size_t k = 0; k < n; ++k) {
    g.ids_.push_back(r.get<std::int32_t>());
    g.reference_.push_back(r.get<Vec3>());
    g.weights_.push_back(r.get<double>());
    if (g.ids_.back() < 0 || (k > 0 && g.ids_.back() <= g.ids_[k - 1]) ||
        !(g.weights_.back() > 0.0) || !g.reference_.back().allFinite())
      throw SnapshotError("strain gauge state is corrupt");
  }
  if (n == 0) return g;
  try {
    g.finish();
  } catch (const std::invalid_argument&) {
    throw SnapshotError("strain gauge state is corrupt (degenerate)");
  }
  return g;
}

}  // namespace grainwave::lab
