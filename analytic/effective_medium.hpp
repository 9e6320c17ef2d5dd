#pragma once
// Effective-medium theory (EMT) for dry random packs of spheres under hydrostatic pressure P
// (docs/theory.md §3). Every model is an affine ("Voigt") average over an isotropic distribution of
// identical contacts; they differ in the pair stiffnesses:
//
//   Hertz–Mindlin (RPH form, §3.2), reduced shear factor f (1 = no slip/rough, 0 = smooth):
//     K = [C²(1−φ)² G_s² P / (18 π² (1−ν_s)²)]^{1/3}
//     G = (2 + 3f − ν_s(1 + 3f))/(5(2 − ν_s)) · [3 C²(1−φ)² G_s² P / (2 π² (1−ν_s)²)]^{1/3}
//   Walton (1987, §3.3), A = (1/4π)(1/G_s − 1/(G_s+λ_s)), B = (1/4π)(1/G_s + 1/(G_s+λ_s)):
//     K = (1/6)[3(1−φ)² C² P / (π⁴ B²)]^{1/3},  G_rough = (3/5) K (5B + A)/(2B + A),
//     G_smooth = (3/5) K, weighted G = f G_rough + (1 − f) G_smooth
//   Digby (1981, §3.4), bonded radius a, contact radius b:
//     (d/R)³ + (3/2)(a/R)²(d/R) = 3π(1−ν_s)P/(2C(1−φ)G_s),  b² = d² + a²
//     S_n = 4G_s b/(1−ν_s), S_τ = 8G_s a/(2−ν_s), K = C(1−φ)S_n/(12πR), G = C(1−φ)(S_n
//     + 1.5S_τ)/(20πR)
//   Paper's power-2 law, unbonded and bonded (§3.6): pair stiffnesses of eqs (1), (4), (6), (8)
//     at the mean contact force F = 4πR²P/(C(1−φ)) (3.1), then the affine average (§3.5)
//     K = C(1−φ) k_n/(6πR),  G = C(1−φ)(k_n + 1.5 k_t)/(10πR).
//
// Velocities from the dry-pack density ρ = (1 − φ) ρ_s: Vp = sqrt((K + 4G/3)/ρ), Vs = sqrt(G/ρ).
// The porosity is held fixed with pressure; the coordination number may vary with it.
// SI units; pressure positive in compression.
#include <Eigen/Core>

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace grainwave::analytic {

// Elastic constants and density of the grain material.
struct GrainProperties {
  double shear_modulus;  // G_s [Pa]
  double poisson_ratio;  // ν_s
  double density;        // ρ_s [kg/m³]

  static GrainProperties from_bulk_and_shear(double bulk_modulus, double shear_modulus,
                                             double density);
  double bulk_modulus() const;  // K_s = 2G(1 + ν)/(3(1 − 2ν))
  double lame_lambda() const;   // λ_s = 2Gν/(1 − 2ν)
};

// Coordination number C(P): constant or a function of the pressure. Keeps d ln C / d ln P for
// the analytic stress exponents.
class Coordination {
 public:
  static Coordination constant(double c);
  // C(P) = c0 + c1 (P / p_ref)^m — the jamming form Z − Z_c ∝ P^m (docs/theory.md §3.7: m = 1/4 for
  // the power-2 law, 1/3 for Hertz).
  static Coordination power_law(double c0, double c1, double reference_pressure, double exponent);
  // Interpolated from a table of (P, C) (see TableInterpolation: clamped outside).
  static Coordination table(std::span<const double> pressures, std::span<const double> values);
  // Any function with its derivative dC/dP.
  static Coordination function(std::function<double(double)> value,
                               std::function<double(double)> derivative);

  double operator()(double pressure) const { return value_(pressure); }
  double log_slope(double pressure) const;  // d ln C / d ln P

 private:
  std::function<double(double)> value_;
  std::function<double(double)> derivative_;
};

struct PackProperties {
  double porosity;            // φ, in (0, 1)
  Coordination coordination;  // C (RPH notation; Z in docs/theory.md §2)
};

// ---- Models ---------------------------------------------------------------------------------

struct HertzMindlin {
  double shear_factor = 1.0;  // f: 1 rough (no slip), 0 smooth
};
struct Walton {
  double shear_factor = 1.0;  // 1 rough (infinite friction), 0 smooth (frictionless)
};
struct Digby {
  double bond_radius_ratio = 0.0;  // a/R, radius of the initially bonded circles over R
};
struct Power2Unbonded {
  double a_k = 1.5e5;           // 1/m (docs/theory.md §0)
  double mean_radius = 0.5e-3;  // m (a_k has units 1/length: only ā_k = a_k R enters)
  double b_ub = 5.0;
};
struct Power2Bonded {
  double a_k = 1.5e5;           // 1/m
  double mean_radius = 0.5e-3;  // m
  double bond_modulus = 4e9;    // E_b [Pa]
  double b_b = 2.0;
};
using EmtModel = std::variant<HertzMindlin, Walton, Digby, Power2Unbonded, Power2Bonded>;

// Command-line names: hertz-mindlin, walton-rough, walton-smooth, digby, power2, power2-bonded.
std::optional<EmtModel> emt_model_from_name(std::string_view name);
std::string emt_model_name(const EmtModel& model);
std::vector<std::string> emt_model_names();

struct EffectiveModuli {
  double pressure;        // P [Pa]
  double coordination;    // C(P)
  double bulk_modulus;    // K [Pa]
  double shear_modulus;   // G [Pa]
  double poisson_ratio;   // ν = (3K − 2G)/(2(3K + G))
  double youngs_modulus;  // E = 9KG/(3K + G)
  double density;         // ρ = (1 − φ) ρ_s
  double vp;              // m/s
  double vs;              // m/s
};

// d ln X / d ln P of the model at one pressure, analytic (including d ln C / d ln P).
// For power laws these are the constants of docs/theory.md §3.6 (Hertz 1/3, 1/6; power-2 1/2, 1/4).
struct StressExponents {
  double bulk;
  double shear;
  double vp;
  double vs;
};

// Throws std::invalid_argument for porosity outside (0, 1), negative pressure, ν_s outside
// (−1, 0.5), non-positive moduli or coordination.
EffectiveModuli effective_moduli(const EmtModel& model, const GrainProperties& grain,
                                 const PackProperties& pack, double pressure);
std::vector<EffectiveModuli> effective_moduli(const EmtModel& model, const GrainProperties& grain,
                                              const PackProperties& pack,
                                              std::span<const double> pressures);
StressExponents stress_exponents(const EmtModel& model, const GrainProperties& grain,
                                 const PackProperties& pack, double pressure);

// Mean contact force of the affine, isotropic pack (3.1): F = 4πR²P/(C(1 − φ)).
double mean_contact_force(double pressure, double radius, double coordination, double porosity);

// ---- General affine average (§3.5) ----------------------------------------------------------

struct AffineModuli {
  double bulk_modulus;
  double shear_modulus;
};

// Identical spheres, isotropic contact distribution, pair stiffnesses k_n, k_t [N/m].
AffineModuli affine_moduli(double k_n, double k_t, double radius, double coordination,
                           double porosity);

// One contact of a (polydisperse) DEM contact list.
struct AffineContact {
  double k_n;                    // normal pair stiffness [N/m]
  double k_t;                    // tangential pair stiffness [N/m]
  double length;                 // l_c, centre distance [m]
  std::array<double, 3> normal;  // unit contact normal n
};

struct AffineEstimate {
  // C_ijkl = (1/V) Σ_c l_c² [k_n n_i n_j n_k n_l + k_t (δ_ik n_j n_l − n_i n_j n_k n_l)]_sym in
  // Voigt notation (11, 22, 33, 23, 13, 12), engineering shear strains.
  Eigen::Matrix<double, 6, 6> stiffness;
  // Isotropic projection, for any fabric: K = (1/9V) Σ k_n l², G = (1/15V) Σ l² (k_n + 1.5 k_t).
  double bulk_modulus;
  double shear_modulus;
};

// The contacts are counted once each (pairs); volume is the specimen volume V.
AffineEstimate affine_estimate(std::span<const AffineContact> contacts, double volume);

}  // namespace grainwave::analytic
