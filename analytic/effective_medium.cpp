#include "analytic/effective_medium.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "analytic/contact_laws.hpp"
#include "analytic/table_interpolation.hpp"

namespace grainwave::analytic {
namespace {

constexpr double kPi = std::numbers::pi;

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// Spelled out for clang 14 (the fuzz preset), which does not deduce aggregates' arguments.
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void validate(const GrainProperties& grain, const PackProperties& pack, double pressure,
              double coordination) {
  require(grain.shear_modulus > 0.0, "grain shear modulus must be positive");
  require(grain.poisson_ratio > -1.0 && grain.poisson_ratio < 0.5,
          "grain Poisson ratio must lie in (-1, 0.5), got " + std::to_string(grain.poisson_ratio));
  require(grain.density > 0.0, "grain density must be positive");
  require(pack.porosity > 0.0 && pack.porosity < 1.0,
          "porosity must lie in (0, 1), got " + std::to_string(pack.porosity));
  require(pressure >= 0.0, "pressure must not be negative, got " + std::to_string(pressure));
  require(coordination > 0.0, "coordination number must be positive, got " +
                                  std::to_string(coordination) +
                                  " at P = " + std::to_string(pressure) + " Pa");
}

void validate(const EmtModel& model) {
  std::visit(Overloaded{
                 [](const HertzMindlin& m) {
                   require(m.shear_factor >= 0.0 && m.shear_factor <= 1.0,
                           "shear factor must lie in [0, 1]");
                 },
                 [](const Walton& m) {
                   require(m.shear_factor >= 0.0 && m.shear_factor <= 1.0,
                           "shear factor must lie in [0, 1]");
                 },
                 [](const Digby& m) {
                   require(m.bond_radius_ratio >= 0.0 && m.bond_radius_ratio < 1.0,
                           "Digby bond radius ratio a/R must lie in [0, 1)");
                 },
                 [](const Power2Unbonded& m) {
                   require(m.a_k > 0.0 && m.mean_radius > 0.0 && m.b_ub > 0.0,
                           "power-2 law needs a_k > 0, radius > 0, b_ub > 0");
                 },
                 [](const Power2Bonded& m) {
                   require(
                       m.a_k > 0.0 && m.mean_radius > 0.0 && m.bond_modulus >= 0.0 && m.b_b > 0.0,
                       "bonded power-2 law needs a_k > 0, radius > 0, E_b >= 0, b_b > 0");
                 },
             },
             model);
}

// Pair stiffnesses per unit radius of one model at one state, and their log-slopes with respect
// to the mean contact force (with the coordination held fixed): everything the affine average
// and the exponents need. K = C(1−φ)k_n/(6πR), G = C(1−φ)(k_n + 1.5k_t)/(10πR).
struct PairStiffness {
  double k_n_over_r;  // Pa
  double k_t_over_r;  // Pa
  double slope_n;     // d ln k_n / d ln F
  double slope_t;     // d ln k_t / d ln F
};

// Real root of x³ + p x − X = 0 for p ≥ 0, X ≥ 0 (monotone cubic), by Cardano in the form
// x = X/(u² + uv + v²), u³ = X/2 + s, v = p/(3u), which has no cancellation.
double monotone_cubic_root(double p, double X) {
  if (X <= 0.0) return 0.0;
  const double s = std::sqrt(X * X / 4.0 + p * p * p / 27.0);
  const double u = std::cbrt(X / 2.0 + s);
  const double v = p / (3.0 * u);
  return X / (u * u + u * v + v * v);
}

struct DigbyGeometry {
  double d, a, b;  // over R
};

DigbyGeometry digby_geometry(const Digby& m, const GrainProperties& grain, double c, double phi,
                             double pressure) {
  const double nu = grain.poisson_ratio;
  const double a = m.bond_radius_ratio;
  const double X =
      3.0 * kPi * (1.0 - nu) * pressure / (2.0 * c * (1.0 - phi) * grain.shear_modulus);
  const double d = monotone_cubic_root(1.5 * a * a, X);
  return {d, a, std::sqrt(d * d + a * a)};
}

// Contact radius over R of two identical Hertzian spheres at the mean force (3.1).
double hertz_radius_ratio(const GrainProperties& grain, double c, double phi, double pressure) {
  return std::cbrt(3.0 * kPi * (1.0 - grain.poisson_ratio) * pressure /
                   (2.0 * c * (1.0 - phi) * grain.shear_modulus));
}

PairStiffness pair_stiffness(const EmtModel& model, const GrainProperties& grain, double c,
                             double phi, double pressure) {
  const double g_s = grain.shear_modulus;
  const double nu = grain.poisson_ratio;
  // Hertz k_n = 2aG/(1−ν), Mindlin no-slip k_t = 4aG/(2−ν) scaled by the shear factor.
  auto hertz_mindlin = [&](double shear_factor) {
    const double a = hertz_radius_ratio(grain, c, phi, pressure);
    return PairStiffness{2.0 * a * g_s / (1.0 - nu), shear_factor * 4.0 * a * g_s / (2.0 - nu),
                         1.0 / 3.0, 1.0 / 3.0};
  };
  return std::visit(
      Overloaded{
          [&](const HertzMindlin& m) { return hertz_mindlin(m.shear_factor); },
          [&](const Walton& m) { return hertz_mindlin(m.shear_factor); },
          [&](const Digby& m) {
            // Digby's S_n, S_τ are twice the pair stiffnesses (docs/theory.md §3.4). S_τ does not
            // depend on the force; d ln b / d ln X follows from the cubic (X ∝ F).
            const DigbyGeometry geo = digby_geometry(m, grain, c, phi, pressure);
            const double dd = geo.d * geo.d;
            const double aa = geo.a * geo.a;
            const double slope_b =
                geo.b > 0.0 ? dd / (geo.b * geo.b) * (dd + 1.5 * aa) / (3.0 * dd + 1.5 * aa)
                            : 1.0 / 3.0;  // a = 0, P = 0: the Hertz limit
            return PairStiffness{2.0 * g_s * geo.b / (1.0 - nu), 4.0 * g_s * geo.a / (2.0 - nu),
                                 slope_b, 0.0};
          },
          [&](const Power2Unbonded& m) {
            const double r = m.mean_radius;
            const Power2UnbondedContact law{power2_contact_coefficient(m.a_k, g_s, nu, r, r),
                                            m.b_ub};
            const ContactResponse cr =
                law.at(law.overlap_for_force(mean_contact_force(pressure, r, c, phi)));
            return PairStiffness{cr.normal_stiffness / r, cr.shear_stiffness / r, 0.5, 0.5};
          },
          [&](const Power2Bonded& m) {
            const double r = m.mean_radius;
            Power2BondedContact law;
            law.k_c = power2_contact_coefficient(m.a_k, g_s, nu, r, r);
            law.k_b = bond_stiffness(m.bond_modulus, r, r);
            law.b_b = m.b_b;
            const double force = mean_contact_force(pressure, r, c, phi);
            // Dynamic (small-oscillation) shear stiffness: eq (8b), without the h_p factor.
            const ContactResponse cr = law.at(law.overlap_for_force(force), false);
            // k_n = sqrt(k_b² + 4 k_c F): d ln k_n/d ln F = 2 k_c F / k_n²;
            // k_t = (k_n + k_b)/(2 b_b): d ln k_t/d ln F = k_n/(k_n + k_b) · d ln k_n/d ln F.
            const double k_n = cr.normal_stiffness;
            const double slope_n = k_n > 0.0 ? 2.0 * law.k_c * force / (k_n * k_n) : 0.5;
            return PairStiffness{k_n / r, cr.shear_stiffness / r, slope_n,
                                 k_n > 0.0 ? k_n / (k_n + law.k_b) * slope_n : 0.5};
          },
      },
      model);
}

// Closed forms of docs/theory.md §3.2–3.4, written as printed there (the affine route above is the
// independent check used by the tests).
AffineModuli closed_form_moduli(const EmtModel& model, const GrainProperties& grain, double c,
                                double phi, double pressure) {
  const double g_s = grain.shear_modulus;
  const double nu = grain.poisson_ratio;
  return std::visit(
      Overloaded{
          [&](const HertzMindlin& m) {
            const double base = c * c * (1.0 - phi) * (1.0 - phi) * g_s * g_s * pressure /
                                (kPi * kPi * (1.0 - nu) * (1.0 - nu));
            const double f = m.shear_factor;
            return AffineModuli{std::cbrt(base / 18.0), (2.0 + 3.0 * f - nu * (1.0 + 3.0 * f)) /
                                                            (5.0 * (2.0 - nu)) *
                                                            std::cbrt(1.5 * base)};
          },
          [&](const Walton& m) {
            const double lambda = grain.lame_lambda();
            const double A = (1.0 / g_s - 1.0 / (g_s + lambda)) / (4.0 * kPi);
            const double B = (1.0 / g_s + 1.0 / (g_s + lambda)) / (4.0 * kPi);
            const double k = std::cbrt(3.0 * (1.0 - phi) * (1.0 - phi) * c * c * pressure /
                                       (std::pow(kPi, 4) * B * B)) /
                             6.0;
            const double g_rough = 0.6 * k * (5.0 * B + A) / (2.0 * B + A);
            const double g_smooth = 0.6 * k;
            return AffineModuli{k, m.shear_factor * g_rough + (1.0 - m.shear_factor) * g_smooth};
          },
          [&](const Digby& m) {
            const DigbyGeometry geo = digby_geometry(m, grain, c, phi, pressure);
            const double s_n = 4.0 * g_s * geo.b / (1.0 - nu);  // over R
            const double s_t = 8.0 * g_s * geo.a / (2.0 - nu);
            return AffineModuli{c * (1.0 - phi) * s_n / (12.0 * kPi),
                                c * (1.0 - phi) * (s_n + 1.5 * s_t) / (20.0 * kPi)};
          },
          [&](const auto&) {
            const PairStiffness k = pair_stiffness(model, grain, c, phi, pressure);
            return affine_moduli(k.k_n_over_r, k.k_t_over_r, 1.0, c, phi);
          },
      },
      model);
}

}  // namespace

GrainProperties GrainProperties::from_bulk_and_shear(double bulk_modulus, double shear_modulus,
                                                     double density) {
  return {shear_modulus,
          (3.0 * bulk_modulus - 2.0 * shear_modulus) / (2.0 * (3.0 * bulk_modulus + shear_modulus)),
          density};
}

double GrainProperties::bulk_modulus() const {
  return 2.0 * shear_modulus * (1.0 + poisson_ratio) / (3.0 * (1.0 - 2.0 * poisson_ratio));
}

double GrainProperties::lame_lambda() const {
  return 2.0 * shear_modulus * poisson_ratio / (1.0 - 2.0 * poisson_ratio);
}

Coordination Coordination::constant(double c) {
  return function([c](double) { return c; }, [](double) { return 0.0; });
}

Coordination Coordination::power_law(double c0, double c1, double reference_pressure,
                                     double exponent) {
  require(reference_pressure > 0.0, "coordination power law: reference pressure must be > 0");
  return function(
      [=](double p) { return c0 + c1 * std::pow(std::max(p, 0.0) / reference_pressure, exponent); },
      [=](double p) {
        if (p <= 0.0) return 0.0;
        return c1 * exponent / reference_pressure *
               std::pow(p / reference_pressure, exponent - 1.0);
      });
}

Coordination Coordination::table(std::span<const double> pressures,
                                 std::span<const double> values) {
  const TableInterpolation table(pressures, values);
  return function([table](double p) { return table(p); },
                  [table](double p) { return table.derivative(p); });
}

Coordination Coordination::function(std::function<double(double)> value,
                                    std::function<double(double)> derivative) {
  Coordination c;
  c.value_ = std::move(value);
  c.derivative_ = std::move(derivative);
  return c;
}

double Coordination::log_slope(double pressure) const {
  if (pressure <= 0.0) return 0.0;
  return pressure * derivative_(pressure) / value_(pressure);
}

std::optional<EmtModel> emt_model_from_name(std::string_view name) {
  if (name == "hertz-mindlin") return HertzMindlin{};
  if (name == "walton-rough") return Walton{1.0};
  if (name == "walton-smooth") return Walton{0.0};
  if (name == "digby") return Digby{};
  if (name == "power2") return Power2Unbonded{};
  if (name == "power2-bonded") return Power2Bonded{};
  return std::nullopt;
}

std::string emt_model_name(const EmtModel& model) {
  return std::visit(Overloaded{
                        [](const HertzMindlin&) { return std::string("hertz-mindlin"); },
                        [](const Walton& m) {
                          if (m.shear_factor == 1.0) return std::string("walton-rough");
                          if (m.shear_factor == 0.0) return std::string("walton-smooth");
                          return std::string("walton");
                        },
                        [](const Digby&) { return std::string("digby"); },
                        [](const Power2Unbonded&) { return std::string("power2"); },
                        [](const Power2Bonded&) { return std::string("power2-bonded"); },
                    },
                    model);
}

std::vector<std::string> emt_model_names() {
  return {"hertz-mindlin", "walton-rough", "walton-smooth", "digby", "power2", "power2-bonded"};
}

double mean_contact_force(double pressure, double radius, double coordination, double porosity) {
  return 4.0 * kPi * radius * radius * pressure / (coordination * (1.0 - porosity));
}

EffectiveModuli effective_moduli(const EmtModel& model, const GrainProperties& grain,
                                 const PackProperties& pack, double pressure) {
  const double c = pack.coordination(pressure);
  validate(grain, pack, pressure, c);
  validate(model);
  const AffineModuli m = closed_form_moduli(model, grain, c, pack.porosity, pressure);
  EffectiveModuli out{};
  out.pressure = pressure;
  out.coordination = c;
  out.bulk_modulus = m.bulk_modulus;
  out.shear_modulus = m.shear_modulus;
  const double k = m.bulk_modulus;
  const double g = m.shear_modulus;
  // At P = 0 a cohesionless pack has K = G = 0: report ν of the ratio limit (g/k is constant).
  const AffineModuli ratio = k > 0.0 ? m : closed_form_moduli(model, grain, c, pack.porosity, 1.0);
  out.poisson_ratio = (3.0 * ratio.bulk_modulus - 2.0 * ratio.shear_modulus) /
                      (2.0 * (3.0 * ratio.bulk_modulus + ratio.shear_modulus));
  out.youngs_modulus = k + g > 0.0 ? 9.0 * k * g / (3.0 * k + g) : 0.0;
  out.density = (1.0 - pack.porosity) * grain.density;
  out.vp = std::sqrt((k + 4.0 * g / 3.0) / out.density);
  out.vs = std::sqrt(g / out.density);
  return out;
}

std::vector<EffectiveModuli> effective_moduli(const EmtModel& model, const GrainProperties& grain,
                                              const PackProperties& pack,
                                              std::span<const double> pressures) {
  std::vector<EffectiveModuli> out;
  out.reserve(pressures.size());
  for (double p : pressures) out.push_back(effective_moduli(model, grain, pack, p));
  return out;
}

StressExponents stress_exponents(const EmtModel& model, const GrainProperties& grain,
                                 const PackProperties& pack, double pressure) {
  const double c = pack.coordination(pressure);
  validate(grain, pack, pressure, c);
  validate(model);
  const double phi = pack.porosity;
  // Every model is K = C(1−φ)k_n/(6πR), G = C(1−φ)(k_n + 1.5k_t)/(10πR) with the pair
  // stiffnesses taken at F ∝ P/C; so d ln K/d ln P = c' + s_n (1 − c'), c' = d ln C/d ln P.
  const double c_slope = pack.coordination.log_slope(pressure);
  // At P = 0 the force-slopes are the P → 0 limits; evaluate the stiffness ratios just above 0.
  const double p_eval = pressure > 0.0 ? pressure : 1e-6;
  const PairStiffness k = pair_stiffness(model, grain, c, phi, p_eval);
  StressExponents e{};
  e.bulk = c_slope + k.slope_n * (1.0 - c_slope);
  const double shear_weight = k.k_n_over_r + 1.5 * k.k_t_over_r;
  e.shear = c_slope + (k.k_n_over_r * k.slope_n + 1.5 * k.k_t_over_r * k.slope_t) / shear_weight *
                          (1.0 - c_slope);
  const AffineModuli m = affine_moduli(k.k_n_over_r, k.k_t_over_r, 1.0, c, phi);
  const double p_modulus = m.bulk_modulus + 4.0 * m.shear_modulus / 3.0;
  e.vp = (m.bulk_modulus * e.bulk + 4.0 * m.shear_modulus / 3.0 * e.shear) / (2.0 * p_modulus);
  e.vs = e.shear / 2.0;
  return e;
}

AffineModuli affine_moduli(double k_n, double k_t, double radius, double coordination,
                           double porosity) {
  const double n = coordination * (1.0 - porosity) / (kPi * radius);
  return {n * k_n / 6.0, n * (k_n + 1.5 * k_t) / 10.0};
}

AffineEstimate affine_estimate(std::span<const AffineContact> contacts, double volume) {
  require(volume > 0.0, "affine estimate: volume must be positive");
  // Voigt index pairs (11, 22, 33, 23, 13, 12).
  constexpr int kI[6] = {0, 1, 2, 1, 0, 0};
  constexpr int kJ[6] = {0, 1, 2, 2, 2, 1};
  AffineEstimate out;
  out.stiffness.setZero();
  double sum_n = 0.0;
  double sum_t = 0.0;
  for (const AffineContact& c : contacts) {
    const auto& n = c.normal;
    const double w = c.length * c.length;
    auto delta = [](int a, int b) { return a == b ? 1.0 : 0.0; };
    for (int p = 0; p < 6; ++p) {
      for (int q = 0; q < 6; ++q) {
        const int i = kI[p], j = kJ[p], k = kI[q], l = kJ[q];
        const double nnnn = n[i] * n[j] * n[k] * n[l];
        // δ_ik n_j n_l symmetrised in (ij), (kl) and (ij)↔(kl).
        const double sym = 0.25 * (delta(i, k) * n[j] * n[l] + delta(j, k) * n[i] * n[l] +
                                   delta(i, l) * n[j] * n[k] + delta(j, l) * n[i] * n[k]);
        out.stiffness(p, q) += w * (c.k_n * nnnn + c.k_t * (sym - nnnn));
      }
    }
    sum_n += w * c.k_n;
    sum_t += w * c.k_t;
  }
  out.stiffness /= volume;
  out.bulk_modulus = sum_n / (9.0 * volume);
  out.shear_modulus = (sum_n + 1.5 * sum_t) / (15.0 * volume);
  return out;
}

}  // namespace grainwave::analytic
