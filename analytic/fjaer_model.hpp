#pragma once
// Fjær's elastic / non-elastic model of static vs dynamic moduli (docs/theory.md §4, reconstructed
// there from Li & Fjær 2012 §1 and §6 and eq 24), integrated along laboratory stress paths.
//
// Axisymmetric states: σ_z = σ_1 axial, σ_x = σ_y = σ_3 lateral; compression positive for
// stress and strain; strains measured from the start of the path. σ_m = (σ_z + 2σ_x)/3,
// γ = ε_z − ε_x (total shear strain). SI units inside (Pa; D in √Pa).
//
// Incremental law (§4.2), A(y) dε = B(y) dσ on (dε_z, dε_x), (dσ_z, dσ_x):
//   elastic (dynamic):   dε_z = (dσ_z − 2ν_d dσ_x)/E_d,  dε_x = ((1 − ν_d)dσ_x − ν_d dσ_z)/E_d
//   term (a), per principal direction (makes eq 24 exact), with the optional ν_a:
//                        dε_z = P χ_a (dσ_z − 2ν_a dσ_x),  dε_x = P χ_a ((1 − ν_a)dσ_x − ν_a dσ_z)
//                        1/P(σ) = 1/P_0 + P_1 σ_ref          (σ_ref = σ_m by default, or σ_z)
//   term (b), loading direction plus lateral companion:
//                        dε_z = q χ_b dε_z,  dε_x = −(β_d/2) q χ_b dε_z,  q = D γ / sqrt(σ_m)
//   A = [[1 − qχ_b, 0], [(β_d/2)qχ_b, 1]]
//   B = [[1/E_d + Pχ_a, −2ν_d/E_d − 2ν_a Pχ_a], [−ν_d/E_d − ν_a Pχ_a, (1 − ν_d)/E_d + (1 −
//   ν_a)Pχ_a]]
// Each leg of a path fixes two of the four increments (§4.3):
//   hydrostatic      dσ_z = dσ_x (control σ_m, stress-controlled)
//   triaxial         dσ_x = 0    (control ε_z, strain-controlled so the post-peak branch exists)
//   uniaxial strain  dε_x = 0    (control ε_z)
// and the 4 × 4 linear system is solved at every right-hand-side evaluation.
//
// Memory (§4.4), one state per term: term (a) is governed by s_a = σ_ref, term (b) by the
// deviator s_b = σ_z − σ_x. A reversal is a change of the loading direction of the control
// variable between legs — an event at the leg boundary (strain softening past a peak, with σ
// falling while ε_z still grows, is not a reversal). Then:
//   virgin loading: χ = 1;
//   unloading from s_rev:          χ_u = min(1, κ_u |s − s_rev| / |s_rev|)
//   reloading from s_rev:          χ_r = (s − s_rev)/(s_virgin − s_rev), clamped to [0, 1];
//     virgin again (an event, CVODE root) once s reaches s_virgin.
// s_virgin is s where the last unloading left virgin loading: the previous maximum of
// docs/theory.md on a rising branch; on a softening branch the (lower) reversal value, so that a
// post-peak reloading curve can rejoin it. χ = 0 at every reversal: small oscillations see the
// dynamic (elastic) moduli.
//
// Two integrators share the right-hand side: CVODE (Adams, events by root finding, the default)
// and a fixed-step classical RK4 (the cross-check; events taken at step ends).
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analytic/effective_medium.hpp"

namespace grainwave::analytic {

// Dynamic (elastic) Young's modulus and Poisson ratio.
struct ElasticPair {
  double youngs_modulus;  // E_d [Pa]
  double poisson_ratio;   // ν_d
};

enum class TableStress { mean, axial };

// E_d(σ), ν_d(σ): from a formula, from an EMT model, or from a table.
class DynamicModuli {
 public:
  using Function = std::function<ElasticPair(double sigma_z, double sigma_x)>;

  static DynamicModuli constant(double youngs_modulus, double poisson_ratio);
  // E_d = E_0 + E_1 (σ_m/σ_0)^n, ν_d constant (docs/theory.md §4.3: n = 1/2 for power-2 contacts;
  // §4.5 indicative: E_0 = 3 GPa, E_1 = 2.2 GPa, σ_0 = 1 MPa, ν_d = 0.18).
  static DynamicModuli power_law(double e0, double e1, double sigma0, double exponent,
                                 double poisson_ratio);
  // The EMT moduli at P = σ_m: E = 9KG/(3K + G), ν = (3K − 2G)/(2(3K + G)).
  static DynamicModuli from_emt(EmtModel model, GrainProperties grain, PackProperties pack);
  // Interpolated (TableInterpolation: Steffen spline, clamped outside) in σ_m or σ_z, e.g. the
  // DEM's own dynamic moduli.
  static DynamicModuli table(std::span<const double> stress, std::span<const double> youngs,
                             std::span<const double> poisson,
                             TableStress variable = TableStress::mean);
  static DynamicModuli function(Function f);

  ElasticPair operator()(double sigma_z, double sigma_x) const { return f_(sigma_z, sigma_x); }

 private:
  Function f_;
};

// Defaults: the indicative Castlegate values of docs/theory.md §4.5.
struct FjaerParameters {
  enum class ReferenceStress { mean, axial };
  double inv_p0 = 1e9;   // 1/P_0 [Pa]
  double p1 = 2300.0;    // P_1, slope of 1/P vs σ_ref [-]
  double d = 350e3;      // D [√Pa] (350 √MPa)
  double beta_d = 1.5;   // lateral / axial ratio of term (b); 1 isochoric, > 1 dilatant
  double nu_a = 0.0;     // Poisson-like ratio of term (a); 0 keeps eq (24) exact
  double kappa_u = 1.0;  // unloading pick-up rate of the memory factor
  ReferenceStress sigma_ref = ReferenceStress::mean;
  bool term_a = true;
  bool term_b = true;
};

enum class LegKind { hydrostatic, triaxial, uniaxial_strain };
// The kind named `name` ("hydrostatic", "triaxial", "uniaxial-strain"); nullopt for any other.
std::optional<LegKind> leg_kind_from_name(std::string_view name);

// One monotonic leg: the control variable (σ_m for hydrostatic, ε_z otherwise) goes from its
// current value to target. Output at `samples` evenly spaced control values after the start, or
// at the given control values (each between start and target, in order). With stop_at_peak a
// strain-controlled loading leg ends at the first peak of σ_z − σ_x instead (if one comes
// before the target): the model softens without bound after the peak (q grows with γ), so
// "to failure" is the natural end of a triaxial leg.
struct Leg {
  LegKind kind;
  double target;
  int samples = 50;
  std::vector<double> output_at = {};
  bool stop_at_peak = false;
};

// Starting state: hydrostatic stress, zero strain, virgin: the specimen is taken to have been
// loaded to `stress` for the first time (or to `preconsolidation` ≥ stress, then unloaded).
struct FjaerStart {
  double stress;                           // σ_z = σ_x [Pa], >= 0
  std::optional<double> preconsolidation;  // largest σ_ref seen before, default = stress
};

struct FjaerPath {
  FjaerStart start;
  std::vector<Leg> legs;

  // Convenience: hydrostatic from `start` through the stress targets (reversals allowed).
  static FjaerPath hydrostatic(double start, std::vector<double> targets, int samples = 50);
  // Triaxial at constant confining stress from the hydrostatic state, axial-strain targets.
  static FjaerPath triaxial(double confining, std::vector<double> axial_strain_targets,
                            int samples = 50);
  // Uniaxial strain from the hydrostatic state, axial-strain targets.
  static FjaerPath uniaxial_strain(double start, std::vector<double> axial_strain_targets,
                                   int samples = 50);
};

enum class FjaerEvent { none, start, reversal, leg_start, peak, virgin_regained };
std::string event_name(FjaerEvent event);

struct FjaerSample {
  int leg;  // index into FjaerPath::legs
  LegKind kind;
  FjaerEvent event;
  double control;  // σ_m (hydrostatic) or ε_z
  double sigma_z, sigma_x, eps_z, eps_x;
  double sigma_m, eps_v, gamma;
  // Dynamic (elastic) moduli at this state.
  double e_dynamic, nu_dynamic, k_dynamic, g_dynamic, h_dynamic;
  // Static tangent moduli of the leg (NaN where not defined for the leg kind):
  double k_static;  // dσ_m/dε_v, hydrostatic
  double e_static;  // dσ_z/dε_z, triaxial (eq 17)
  double h_static;  // dσ_z/dε_z, uniaxial strain (eq 22)
  double nu_static;  // −dε_x/dε_z triaxial (eq 18); dσ_x/(dσ_x + dσ_z) uniaxial strain (eq 21)
  double p;          // virgin non-elastic compliance P(σ) [1/Pa]
  double inv_p;      // 1/P [Pa]
  double p_eq24;     // (1/K_static − 1/K_dynamic)/3 (hydrostatic legs; NaN otherwise)
  double q;          // D γ / sqrt(σ_m)
  double chi_a, chi_b;
  // Raw tangent d(σ_z, σ_x, ε_z, ε_x)/d(control).
  double dsigma_z, dsigma_x, deps_z, deps_x;
};

struct FjaerPeak {
  int leg;
  double sigma_z, sigma_x, eps_z, eps_x;
};

struct FjaerResult {
  std::vector<FjaerSample> samples;
  std::vector<FjaerPeak> peaks;  // maxima of σ_z − σ_x on strain-controlled loading legs
  long rhs_evaluations = 0;
};

struct FjaerSolverOptions {
  enum class Method { cvode, rk4 };
  Method method = Method::cvode;
  double relative_tolerance = 1e-10;  // CVODE
  int rk4_steps_per_sample = 200;     // RK4: fixed steps between output points
};

class FjaerModel {
 public:
  FjaerModel(FjaerParameters parameters, DynamicModuli dynamic);

  // Throws std::invalid_argument for an invalid path or parameters, std::domain_error when the
  // state leaves the model's domain (a tensile principal stress, 1/P ≤ 0, E_d ≤ 0, a singular
  // increment such as a peak on a stress-controlled leg).
  FjaerResult run(const FjaerPath& path, const FjaerSolverOptions& options = {}) const;

  const FjaerParameters& parameters() const { return parameters_; }
  const DynamicModuli& dynamic() const { return dynamic_; }

 private:
  FjaerParameters parameters_;
  DynamicModuli dynamic_;
};

// Triaxial test summary: the first peak, and E_50, ν_50 as in Li & Fjær (2012) ¶57: tangent
// slopes of σ_z vs ε_z and of −ε_x vs ε_z at 50 % of the peak differential stress (pre-peak).
struct TriaxialSummary {
  bool peak_found;
  FjaerPeak peak;
  double e50;
  double nu50;
};
TriaxialSummary triaxial_summary(const FjaerModel& model, double confining, double max_axial_strain,
                                 const FjaerSolverOptions& options = {});

}  // namespace grainwave::analytic
