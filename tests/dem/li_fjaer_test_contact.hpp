#pragma once
// The test contact of the Li–Fjær law tests (docs/theory.md §1): unequal radii, a fixed contact
// frame, the law's constants written out from the formulas, and the kinematics of one step.
#include <Eigen/Geometry>
#include <algorithm>
#include <numbers>

#include "dem/laws/li_fjaer_law.hpp"

namespace grainwave::dem::li_fjaer_testing {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadiusI = 0.45e-3;  // unequal radii: r_s = r_i, r_1 + r_2 = 1 mm
inline constexpr double kRadiusJ = 0.55e-3;

// A fixed contact frame: normal n, shear direction t, bending axis b (t, b in the contact plane).
inline const Vec3 kNormal = Vec3(1.0, 2.0, 2.0) / 3.0;
inline const Vec3 kShearAxis = Vec3(2.0, 1.0, -2.0) / 3.0;
inline const Vec3 kBendAxis = kNormal.cross(kShearAxis);

// Contact constants of docs/theory.md §1 for the test radii, written out from the formulas.
struct Constants {
  double r_s, area, k_c, k_cbroken, k_b;
};
inline Constants constants(const LiFjaerLaw::Params& p, double r1 = kRadiusI,
                           double r2 = kRadiusJ) {
  const double r_s = std::min(r1, r2);
  const double a = kPi * r_s * r_s;
  return {r_s, a, p.a_k * p.G_s * a / ((r1 + r2) * (1.0 - p.nu_s)),
          p.a_kbroken * p.G_s * a / ((r1 + r2) * (1.0 - p.nu_s)), p.E_b * a / (r1 + r2)};
}

// One step's kinematics of a contact of radii r_i, r_j in the frame (n, t, b): overlap, its
// increment, a shear increment along t and a bending increment about b.
inline ContactKinematics step_kinematics(const Vec3& normal, const Vec3& shear_axis,
                                         const Vec3& bend_axis, double r_i, double r_j,
                                         double overlap, double d_overlap, double d_shear,
                                         double d_theta) {
  ContactKinematics k{};
  k.normal = normal;
  k.overlap = overlap;
  k.overlap_increment = d_overlap;
  k.shear_increment = d_shear * shear_axis;
  k.bend_increment = d_theta * bend_axis;
  k.radius_i = r_i;
  k.radius_j = r_j;
  k.effective_mass = 1e-6;
  k.dt = 1e-7;
  return k;
}

// The same for the test contact above.
inline ContactKinematics kinematics(double overlap, double d_overlap = 0.0, double d_shear = 0.0,
                                    double d_theta = 0.0) {
  return step_kinematics(kNormal, kShearAxis, kBendAxis, kRadiusI, kRadiusJ, overlap, d_overlap,
                         d_shear, d_theta);
}

}  // namespace grainwave::dem::li_fjaer_testing
