#include "analytic/lattice.hpp"

#include <cmath>
#include <numbers>

namespace grainwave::analytic {

CubicElasticConstants simple_cubic_elastic_constants(double normal_stiffness,
                                                     double shear_stiffness,
                                                     double neighbour_distance) {
  const double a = neighbour_distance;
  return {normal_stiffness / a, 0.0, shear_stiffness / (2.0 * a)};
}

CubicElasticConstants fcc_elastic_constants(double normal_stiffness, double shear_stiffness,
                                            double neighbour_distance) {
  const double a = std::sqrt(2.0) * neighbour_distance;
  return {2.0 * (normal_stiffness + shear_stiffness) / a, (normal_stiffness - shear_stiffness) / a,
          (normal_stiffness + shear_stiffness) / a};
}

double fcc_density(double particle_mass, double neighbour_distance) {
  const double a = std::sqrt(2.0) * neighbour_distance;
  return 4.0 * particle_mass / (a * a * a);
}

double Fcc100Waves::plane_spacing() const {
  return neighbour_distance / std::sqrt(2.0);
}

double Fcc100Waves::longitudinal_velocity() const {
  return std::sqrt(2.0) * neighbour_distance *
         std::sqrt((normal_stiffness + shear_stiffness) / (2.0 * particle_mass));
}

double Fcc100Waves::transverse_velocity() const {
  return plane_spacing() * std::sqrt((normal_stiffness + shear_stiffness) / particle_mass);
}

double Fcc100Waves::cutoff_angular_frequency() const {
  return 2.0 * std::sqrt(2.0 * (normal_stiffness + shear_stiffness) / particle_mass);
}

double Fcc100Waves::cutoff_frequency() const {
  return cutoff_angular_frequency() / (2.0 * std::numbers::pi);
}

double Fcc100Waves::longitudinal_phase_velocity(double frequency) const {
  const double w = 2.0 * std::numbers::pi * frequency;
  return 0.5 * plane_spacing() * w / std::asin(w / cutoff_angular_frequency());
}

double Fcc100Waves::longitudinal_group_velocity(double frequency) const {
  const double x = 2.0 * std::numbers::pi * frequency / cutoff_angular_frequency();
  return longitudinal_velocity() * std::sqrt(1.0 - x * x);
}

double fcc_hydrostatic_pressure(double contact_force, double neighbour_distance) {
  return 2.0 * std::sqrt(2.0) * contact_force / (neighbour_distance * neighbour_distance);
}

double fcc_hydrostatic_bulk_modulus(double path_stiffness, double contact_force,
                                    double reference_distance, double neighbour_distance) {
  const double d = neighbour_distance, d0 = reference_distance;
  return 2.0 * std::sqrt(2.0) / 3.0 *
         (path_stiffness * d0 / (d * d) + 2.0 * contact_force * d0 / (d * d * d));
}

}  // namespace grainwave::analytic
