#pragma once
// Contact force laws in closed form, for one pair of spheres (docs/theory.md §1.1–1.2, §3.5).
//
// Conventions: overlap δ > 0 means the spheres interpenetrate; the normal force is positive in
// compression; stiffnesses are pair stiffnesses k = dF/dδ (δ = approach of the two centres), the
// ones a DEM code uses. SI units throughout (N, m, Pa).
//
//   Hertz (eq 2 and its general form):  F = (4/3) E* sqrt(R*) δ^{3/2},  k_n = 2 E* a,  a = sqrt(R*
//   δ) Mindlin no-slip tangential:         k_t = 8 G* a Li–Fjær unbonded (eq 1, 4):         F = k_c
//   δ²,  k_n = 2 k_c δ,  k_s = k_c δ / b_ub Li–Fjær bonded (eq 6, 8):           F = k_c δ² + k_b δ
//   (δ > 0),  F = k_b δ (δ ≤ 0)
//                                       k_n = 2 k_c δ + k_b = sqrt(k_b² + 4 k_c F) (δ > 0), k_b (δ
//                                       ≤ 0) k_s = (k_c δ + k_b)/b_b (δ > 0), k_b/b_b (δ ≤ 0),
//                                       times (1 − h_p) while |F_s| grows (eq 8a)
namespace grainwave::analytic {

// ---- Hertz–Mindlin ---------------------------------------------------------------------------

// Effective (pair) elastic constants of two spheres in contact.
struct HertzPair {
  double effective_modulus;        // E* = [(1 − ν1²)/E1 + (1 − ν2²)/E2]^-1
  double effective_shear_modulus;  // G* = [(2 − ν1)/G1 + (2 − ν2)/G2]^-1
  double effective_radius;         // R* = R1 R2 / (R1 + R2)

  // Two spheres given by shear modulus, Poisson ratio and radius.
  static HertzPair of(double shear_modulus_1, double poisson_1, double radius_1,
                      double shear_modulus_2, double poisson_2, double radius_2);
  // Two identical spheres: E* = G/(1 − ν), G* = G/(2(2 − ν)), R* = R/2.
  static HertzPair identical(double shear_modulus, double poisson, double radius);
};

double hertz_contact_radius(const HertzPair& pair, double overlap);    // a = sqrt(R* δ)
double hertz_normal_force(const HertzPair& pair, double overlap);      // (4/3) E* sqrt(R*) δ^1.5
double hertz_normal_stiffness(const HertzPair& pair, double overlap);  // 2 E* a
double hertz_overlap_for_force(const HertzPair& pair, double force);   // inverse of the force
double mindlin_tangential_stiffness(const HertzPair& pair, double overlap);  // 8 G* a (no slip)

// ---- The paper's power-2 law -----------------------------------------------------------------

// k_c = a_k G_s π r_small² / ((r1 + r2)(1 − ν_s))  [N/m²]; a_k in 1/m (docs/theory.md §1.1).
double power2_contact_coefficient(double a_k, double grain_shear_modulus, double grain_poisson,
                                  double radius_1, double radius_2);
// k_b = E_b π r_small² / (r1 + r2)  [N/m] (docs/theory.md §1.2).
double bond_stiffness(double bond_modulus, double radius_1, double radius_2);

// Normal force, tangent normal stiffness and incremental shear stiffness at one elastic overlap.
struct ContactResponse {
  double normal_force;      // F_n [N], compression > 0
  double normal_stiffness;  // k_n = dF_n/dδ [N/m]
  double shear_stiffness;   // k_s: ΔF_s = −k_s Δu_s [N/m]
};

// Unbonded (and, with k_cbroken and b_broken, broken) contact, eqs (1), (4) / (10), (11).
struct Power2UnbondedContact {
  double k_c;         // N/m²
  double b_ub = 5.0;  // normal secant / shear stiffness ratio (b_broken = 8 for eq 11)
  ContactResponse at(double elastic_overlap) const;
  double overlap_for_force(double force) const;  // sqrt(F/k_c), F ≥ 0
};

// Bonded contact, eqs (6), (8a/8b).
struct Power2BondedContact {
  double k_c;  // N/m²
  double k_b;  // N/m
  double b_b = 2.0;
  double h_p = 0.1;  // plastic fraction of the shear increment while |F_s| grows (eq 8a)
  // shear_loading: |F_s| increasing (eq 8a, factor 1 − h_p) or decreasing (eq 8b).
  ContactResponse at(double elastic_overlap, bool shear_loading = false) const;
  // δ for a compressive force: (−k_b + sqrt(k_b² + 4 k_c F))/(2 k_c); F/k_b in tension.
  double overlap_for_force(double force) const;
};

}  // namespace grainwave::analytic
