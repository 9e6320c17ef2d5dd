#include "analytic/contact_laws.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grainwave::analytic {
namespace {

double positive_part(double x) {
  return x > 0.0 ? x : 0.0;
}

}  // namespace

HertzPair HertzPair::of(double shear_modulus_1, double poisson_1, double radius_1,
                        double shear_modulus_2, double poisson_2, double radius_2) {
  // E = 2G(1 + ν), so (1 − ν²)/E = (1 − ν)/(2G).
  const double compliance =
      (1.0 - poisson_1) / (2.0 * shear_modulus_1) + (1.0 - poisson_2) / (2.0 * shear_modulus_2);
  const double shear_compliance =
      (2.0 - poisson_1) / shear_modulus_1 + (2.0 - poisson_2) / shear_modulus_2;
  return {1.0 / compliance, 1.0 / shear_compliance, radius_1 * radius_2 / (radius_1 + radius_2)};
}

HertzPair HertzPair::identical(double shear_modulus, double poisson, double radius) {
  return of(shear_modulus, poisson, radius, shear_modulus, poisson, radius);
}

double hertz_contact_radius(const HertzPair& pair, double overlap) {
  return std::sqrt(pair.effective_radius * positive_part(overlap));
}

double hertz_normal_force(const HertzPair& pair, double overlap) {
  const double d = positive_part(overlap);
  return 4.0 / 3.0 * pair.effective_modulus * std::sqrt(pair.effective_radius) * d * std::sqrt(d);
}

double hertz_normal_stiffness(const HertzPair& pair, double overlap) {
  return 2.0 * pair.effective_modulus * hertz_contact_radius(pair, overlap);
}

double hertz_overlap_for_force(const HertzPair& pair, double force) {
  const double f = positive_part(force);
  return std::cbrt(
      std::pow(3.0 * f / (4.0 * pair.effective_modulus * std::sqrt(pair.effective_radius)), 2.0));
}

double mindlin_tangential_stiffness(const HertzPair& pair, double overlap) {
  return 8.0 * pair.effective_shear_modulus * hertz_contact_radius(pair, overlap);
}

double power2_contact_coefficient(double a_k, double grain_shear_modulus, double grain_poisson,
                                  double radius_1, double radius_2) {
  const double r_small = std::min(radius_1, radius_2);
  return a_k * grain_shear_modulus * std::numbers::pi * r_small * r_small /
         ((radius_1 + radius_2) * (1.0 - grain_poisson));
}

double bond_stiffness(double bond_modulus, double radius_1, double radius_2) {
  const double r_small = std::min(radius_1, radius_2);
  return bond_modulus * std::numbers::pi * r_small * r_small / (radius_1 + radius_2);
}

ContactResponse Power2UnbondedContact::at(double elastic_overlap) const {
  const double d = positive_part(elastic_overlap);
  return {k_c * d * d, 2.0 * k_c * d, k_c * d / b_ub};  // eq (1); eq (4)
}

double Power2UnbondedContact::overlap_for_force(double force) const {
  return std::sqrt(positive_part(force) / k_c);
}

ContactResponse Power2BondedContact::at(double elastic_overlap, bool shear_loading) const {
  const double shear_factor = shear_loading ? 1.0 - h_p : 1.0;  // eq (8a) vs (8b)
  const double d = elastic_overlap;
  if (d > 0.0) {  // eq (6), compression: grain contact in parallel with the cement
    return {k_c * d * d + k_b * d, 2.0 * k_c * d + k_b, shear_factor * (k_c * d + k_b) / b_b};
  }
  return {k_b * d, k_b, shear_factor * k_b / b_b};  // eq (6), tension: cement only
}

double Power2BondedContact::overlap_for_force(double force) const {
  if (force <= 0.0) return force / k_b;
  // Written as 2F/(k_b + sqrt(k_b² + 4 k_c F)) to avoid cancellation when k_c F ≪ k_b².
  return 2.0 * force / (k_b + std::sqrt(k_b * k_b + 4.0 * k_c * force));
}

}  // namespace grainwave::analytic
