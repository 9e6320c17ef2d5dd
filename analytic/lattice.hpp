#pragma once
// Exact answers for cubic lattices of identical spheres with nearest-neighbour normal (k_n) and
// tangential (k_t) springs, rotations free (docs/theory.md §7.4 (e)–(g)).
//
//   SC  (edge a = d, 6 neighbours):   C11 = k_n/a,  C12 = 0,  C44 = k_t/(2a)
//   FCC (edge a_c = √2 d, 12):        C11 = 2(k_n + k_t)/a_c,  C12 = (k_n − k_t)/a_c,
//                                     C44 = (k_n + k_t)/a_c,   ρ = 4m/a_c³
//   FCC [100] longitudinal: (100) planes a_c/2 apart with inter-plane stiffness per particle
//   K_p = 2(k_n + k_t): ω = 2 sqrt(K_p/m) |sin(q a_c/4)|, V_L = a_c sqrt((k_n + k_t)/(2m)),
//   V_T = (a_c/2) sqrt((k_n + k_t)/m)
//   FCC hydrostatic compression (all 12 contacts alike, affine; d = d0 (1 − ε)):
//     P = 2√2 F/d²,  K = (1/3) dP/dε = (2√2/3) (k d0/d² + 2 F d0/d³)
//   with k = dF/du the contact's stiffness along the path (k_n unloading, (1 − f_p) k_n loading);
//   at d = d0 = 2R and F/(k d) → 0 this is docs/theory.md's K_dyn = √2 k_n/(3R).
// Stiffnesses are the tangent values at the current contact force. SI units, compression > 0.
namespace grainwave::analytic {

struct CubicElasticConstants {
  double c11, c12, c44;  // Pa
  double bulk_modulus() const { return (c11 + 2.0 * c12) / 3.0; }
};

CubicElasticConstants simple_cubic_elastic_constants(double normal_stiffness,
                                                     double shear_stiffness,
                                                     double neighbour_distance);
CubicElasticConstants fcc_elastic_constants(double normal_stiffness, double shear_stiffness,
                                            double neighbour_distance);

// Mass density of an FCC lattice of particles of mass m at neighbour distance d: 4m/(√2 d)³.
double fcc_density(double particle_mass, double neighbour_distance);

// [100] waves of an FCC lattice (docs/theory.md §7.4 (f), exact dispersion of the longitudinal
// one).
struct Fcc100Waves {
  double normal_stiffness, shear_stiffness;  // N/m
  double particle_mass;                      // kg
  double neighbour_distance;                 // m

  double plane_spacing() const;                                // a_c/2
  double longitudinal_velocity() const;                        // long-wave V_L
  double transverse_velocity() const;                          // long-wave V_T
  double cutoff_angular_frequency() const;                     // ω_c = 2 sqrt(2(k_n + k_t)/m)
  double cutoff_frequency() const;                             // ω_c / 2π
  double longitudinal_phase_velocity(double frequency) const;  // below the cut-off
  double longitudinal_group_velocity(double frequency) const;
};

// Hydrostatic FCC compression (docs/theory.md §7.4 (g) with the geometric terms kept).
double fcc_hydrostatic_pressure(double contact_force, double neighbour_distance);
// K = (1/3) dP/dε at contact stiffness k along the path, force F, reference distance d0 (ε = 0)
// and current distance d.
double fcc_hydrostatic_bulk_modulus(double path_stiffness, double contact_force,
                                    double reference_distance, double neighbour_distance);

}  // namespace grainwave::analytic
