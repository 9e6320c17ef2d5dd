// Interior strain gauge (lab/strain_gauge.hpp): the particles at least `margin` inside every plate
// are the gauge; an affine motion of the whole pack comes back as its small strain to rounding
// (rotation and translation excluded); a motion confined to the boundary layer is not seen; the
// state round-trips bitwise; too small an interior is refused with the numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "lab/strain_field.hpp"
#include "lab/strain_gauge.hpp"
#include "tests/dem/dem_test_support.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;
namespace gt = grainwave::dem::testing;

namespace {

// 12³ jittered sites 1.1 mm apart in a box with walls at the pack's edges.
gt::Pack pack() {
  return gt::jittered_lattice(12, 1.1e-3, 0.4e-3, 0.5e-3, 0.2e-3, 7);
}

void move_affinely(Simulation& sim, const std::vector<Vec3>& reference, const Eigen::Matrix3d& h,
                   const Vec3& shift) {
  for (std::size_t id = 0; id < reference.size(); ++id)
    sim.set_position(static_cast<int>(id), reference[id] + h * reference[id] + shift);
}

}  // namespace

TEST(StrainGauge, TakesTheParticlesAtLeastTheMarginInsideEveryPlate) {
  const gt::Pack p = pack();
  const Simulation sim(p.model, p.positions);
  const double margin = 2.2e-3;
  const StrainGauge gauge(sim, margin);
  std::size_t inside = 0;
  for (const Vec3& x : p.positions)
    if (((x - p.model.box.lo).array() >= margin).all() &&
        ((p.model.box.hi - x).array() >= margin).all())
      ++inside;
  EXPECT_EQ(gauge.size(), inside);
  EXPECT_GT(inside, 300u);
  EXPECT_LT(inside, p.positions.size() / 2);
}

TEST(StrainGauge, AffineMotionReturnsItsSmallStrainExactly) {
  const gt::Pack p = pack();
  Simulation sim(p.model, p.positions);
  sim.rebuild_neighbours();  // re-sorts the storage: the gauge works by id
  const StrainGauge gauge(sim, 2e-3);
  Eigen::Matrix3d h;  // stretch, shear and a rotation part
  h << -0.003, 0.0012, 0.0004, -0.0008, 0.001, 0.0, 0.0002, 0.0, -0.006;
  move_affinely(sim, p.positions, h, Vec3(1e-5, -2e-5, 3e-6));
  const Eigen::Matrix3d expected = -0.5 * (h + h.transpose());  // compression positive
  EXPECT_LT((gauge.strain(sim) - expected).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((gauge.normal_strain(sim) - expected.diagonal()).cwiseAbs().maxCoeff(), 1e-14);
  // A rigid rotation (small) leaves no first-order strain.
  Eigen::Matrix3d w;
  w << 0.0, 1e-4, -2e-4, -1e-4, 0.0, 3e-4, 2e-4, -3e-4, 0.0;
  move_affinely(sim, p.positions, w, Vec3::Zero());
  EXPECT_LT(gauge.strain(sim).cwiseAbs().maxCoeff(), 1e-15);
}

// The reason for the gauge: a boundary layer that compacts (here: the outer particles pushed
// inwards) moves the plates' strain but not the interior's.
TEST(StrainGauge, BoundaryLayerCompactionIsNotSeen) {
  const gt::Pack p = pack();
  Simulation sim(p.model, p.positions);
  const double margin = 2.2e-3;
  const StrainGauge gauge(sim, margin);
  const Vec3 centre = 0.5 * (p.model.box.lo + p.model.box.hi);
  for (std::size_t id = 0; id < p.positions.size(); ++id) {
    const Vec3 x = p.positions[id];
    const bool outer = !(((x - p.model.box.lo).array() >= margin).all() &&
                         ((p.model.box.hi - x).array() >= margin).all());
    if (outer) sim.set_position(static_cast<int>(id), x + 0.01 * (centre - x));
  }
  EXPECT_EQ(gauge.strain(sim).cwiseAbs().maxCoeff(), 0.0);
}

TEST(StrainGauge, StateRoundTripsBitwise) {
  const gt::Pack p = pack();
  Simulation sim(p.model, p.positions);
  const StrainGauge gauge(sim, 2e-3);
  std::vector<unsigned char> bytes;
  grainwave::common::ByteWriter w(bytes);
  gauge.save(w);
  grainwave::common::ByteReader r(bytes.data(), bytes.size());
  const StrainGauge back = StrainGauge::load(r);
  EXPECT_EQ(r.remaining(), 0u);
  EXPECT_EQ(back.size(), gauge.size());
  EXPECT_EQ(back.last_id(), gauge.last_id());
  Eigen::Matrix3d h;
  h << 0.001, 0.0, 0.0, 0.0, 0.002, 0.0005, 0.0, 0.0, -0.004;
  move_affinely(sim, p.positions, h, Vec3::Zero());
  const Eigen::Matrix3d a = gauge.strain(sim), b = back.strain(sim);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(a.data()[i], b.data()[i]);
  // Truncated data is a SnapshotError.
  bytes.resize(bytes.size() - 5);
  grainwave::common::ByteReader cut(bytes.data(), bytes.size());
  EXPECT_THROW(StrainGauge::load(cut), SnapshotError);
}

TEST(StrainGauge, TooSmallAnInteriorIsRefusedWithItsCount) {
  const gt::Pack p = gt::jittered_lattice(4, 1.1e-3, 0.4e-3, 0.5e-3, 0.1e-3, 7);
  const Simulation sim(p.model, p.positions);
  try {
    const StrainGauge gauge(sim, 1.5e-3);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("holds 8 particles"), std::string::npos) << what;
    EXPECT_NE(what.find("at least 50"), std::string::npos) << what;
  }
  EXPECT_THROW(StrainGauge(sim, -1.0), std::invalid_argument);
}
