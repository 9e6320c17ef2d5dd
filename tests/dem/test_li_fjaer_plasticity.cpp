// The plastic overlap laws (Li & Fjær 2012 eqs 3 and 7) against exact integrals: step-size
// convergence of the incremental update along monotonic loading, and the restitution coefficients
// of a two-body impact (docs/theory.md §7.4 (b)).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "dem/laws/li_fjaer_law.hpp"

namespace {

using grainwave::dem::ContactKinematics;
using grainwave::dem::ContactResponse;
using grainwave::dem::LiFjaerLaw;
using grainwave::dem::PlasticFractionReading;
using grainwave::dem::Vec3;
using Params = LiFjaerLaw::Params;
using History = LiFjaerLaw::History;

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 0.5e-3;  // two equal spheres (docs/theory.md §7.4 (b))
constexpr double kDensity = 3310.0;

double k_c(const Params& p) {  // equal spheres: k_c = a_k G_s π r / (2 (1 − ν_s))
  return p.a_k * p.G_s * kPi * kRadius / (2.0 * (1.0 - p.nu_s));
}

ContactKinematics kinematics(double overlap, double d_overlap) {
  ContactKinematics k{};
  k.normal = Vec3::UnitZ();
  k.overlap = overlap;
  k.overlap_increment = d_overlap;
  k.shear_increment = Vec3::Zero();
  k.bend_increment = Vec3::Zero();
  k.radius_i = kRadius;
  k.radius_j = kRadius;
  return k;
}

// Composite Gauss–Legendre quadrature (5 points per panel): ~1e-15 relative for smooth f.
double integrate(const std::function<double(double)>& f, double a, double b, int panels = 200) {
  static constexpr double x[] = {0.0, 0.5384693101056831, 0.9061798459386640};
  static constexpr double w[] = {0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int i = 0; i < panels; ++i) {
    const double mid = a + (i + 0.5) * h, half = 0.5 * h;
    sum += w[0] * f(mid);
    for (int j = 1; j < 3; ++j) sum += w[j] * (f(mid - half * x[j]) + f(mid + half * x[j]));
  }
  return sum * 0.5 * h;
}

// Root of a monotonically increasing g on [lo, hi] by bisection (to the last bit).
double solve_increasing(const std::function<double(double)>& g, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Eq (3) along monotonic loading of an unbonded contact: dδ/du = 1 − f_p(k_c δ²). With x = p_c k_c
// δ², 1 − f_p = (A + B x)/(1 + x), B = 1 − p_b, A = 1 − p_a ((p_a − p_b) reading) or
// 1 − p_b − p_a p_b (literal reading), so du/dδ = (1 + x)/(A + B x) integrates in closed form:
//   u(δ) = δ/B + (1 − A/B) atan(δ sqrt(B a/A)) / sqrt(A B a),   a = p_c k_c.
struct ExactLoading {
  double A, B, a;
  double overlap(double delta) const {
    return delta / B +
           (1.0 - A / B) * std::atan(delta * std::sqrt(B * a / A)) / std::sqrt(A * B * a);
  }
  double rate(double delta) const {  // du/dδ
    const double x = a * delta * delta;
    return (1.0 + x) / (A + B * x);
  }
  double delta_at(double u) const {
    return solve_increasing([&](double d) { return overlap(d) - u; }, 0.0, u);
  }
};
ExactLoading exact_loading(const Params& p) {
  const double A = p.plastic_fraction_reading == PlasticFractionReading::difference
                       ? 1.0 - p.p_a
                       : 1.0 - p.p_b - p.p_a * p.p_b;
  return {A, 1.0 - p.p_b, p.p_c * k_c(p)};
}

// The law's elastic overlap after loading a fresh unbonded contact from 0 to u in n equal steps.
double incremental_delta(const Params& p, double u, int n) {
  History h;
  for (int s = 1; s <= n; ++s) LiFjaerLaw::compute(kinematics(u * s / n, u / n), p, h);
  return u - h.plastic_overlap;
}

}  // namespace

// The closed form above is the integral of eq (3)'s rate: check it against quadrature first.
TEST(LiFjaerPlasticity, Eq3ClosedFormIntegralMatchesQuadrature) {
  for (const PlasticFractionReading reading :
       {PlasticFractionReading::difference, PlasticFractionReading::product}) {
    Params p;
    p.plastic_fraction_reading = reading;
    const ExactLoading exact = exact_loading(p);
    for (const double delta : {1e-8, 3e-7, 1e-6, 3e-6}) {
      const double quadrature = integrate([&](double d) { return exact.rate(d); }, 0.0, delta);
      EXPECT_NEAR(exact.overlap(delta), quadrature, 1e-12 * quadrature);
    }
  }
}

// Eq (3): the incremental plastic update (f_p at the force of the previous step) converges to the
// exact integral at first order as the increment shrinks, for both readings of the numerator.
TEST(LiFjaerPlasticity, Eq3IncrementalUpdateConvergesAtFirstOrderToTheExactIntegral) {
  for (const PlasticFractionReading reading :
       {PlasticFractionReading::difference, PlasticFractionReading::product}) {
    Params p;
    p.plastic_fraction_reading = reading;
    const ExactLoading exact = exact_loading(p);
    const double u = 1e-5;  // loads to F ≈ 20-40 N: p_c F from 0 to ≈ 5, the whole transition
    const double delta = exact.delta_at(u);
    ASSERT_GT(p.p_c * k_c(p) * delta * delta, 2.0);
    std::vector<double> errors;
    for (int n = 25; n <= 25 * 256; n *= 2) {
      errors.push_back(std::abs(incremental_delta(p, u, n) - delta) / delta);
    }
    for (std::size_t i = 1; i < errors.size(); ++i) {
      const double order = std::log2(errors[i - 1] / errors[i]);
      EXPECT_GT(order, 0.9) << "steps " << 25 * (1 << i);
      EXPECT_LT(order, 1.1) << "steps " << 25 * (1 << i);  // first order, as it should be
    }
    EXPECT_LT(errors.back(), 1e-3);
  }
}

namespace {

// A head-on impact of two equal spheres at approach speed v, integrated with the law (leapfrog on
// the overlap, F_n on the reduced mass); returns e = rebound speed / approach speed.
double impact_restitution(const Params& p, double v, bool bonded) {
  const double mass = 4.0 / 3.0 * kPi * std::pow(kRadius, 3) * kDensity;
  const double reduced = 0.5 * mass;
  // Step from the elastic penetration depth: ~1e5 steps per impact.
  const double depth = std::cbrt(1.5 * reduced * v * v / k_c(p));
  const double dt = depth / v / 2e4;
  History h;
  if (bonded) LiFjaerLaw::bond(h, kinematics(0.0, 0.0));
  double u = 0.0, w = v;  // overlap and its rate (approach > 0)
  bool loaded = false;
  for (long s = 0; s < 100'000'000; ++s) {
    const double du = w * dt;
    u += du;
    const ContactResponse out = LiFjaerLaw::compute(kinematics(u, du), p, h);
    w -= out.normal_force / reduced * dt;
    loaded = loaded || out.normal_force > 0.0;
    if (loaded && out.normal_force <= 0.0 && w < 0.0) return -w / v;
  }
  return std::nan("");
}

// Physics.md §7.4 (b): the exact restitution of the unbonded law: solve
//   ½ m* v² = (1/(2 sqrt k_c)) ∫_0^F_max sqrt(F)(1 + p_c F)/((1 − p_a) + (1 − p_b) p_c F) dF
// for F_max; then e² = [F_max^{3/2} / (3 sqrt k_c)] / (½ m* v²).
double exact_unbonded_restitution(const Params& p, double v) {
  const double mass = 4.0 / 3.0 * kPi * std::pow(kRadius, 3) * kDensity;
  const double energy = 0.25 * mass * v * v;
  const double k = k_c(p);
  auto work = [&](double f_max) {  // F = s²: dF = 2 s ds
    return integrate(
               [&](double s) {
                 const double f = s * s;
                 return 2.0 * s * std::sqrt(f) * (1.0 + p.p_c * f) /
                        ((1.0 - p.p_a) + (1.0 - p.p_b) * p.p_c * f);
               },
               0.0, std::sqrt(f_max)) /
           (2.0 * std::sqrt(k));
  };
  const double f_max = solve_increasing([&](double f) { return work(f) - energy; }, 0.0, 1e4);
  return std::sqrt(std::pow(f_max, 1.5) / (3.0 * std::sqrt(k)) / energy);
}

}  // namespace

// Eq (3), docs/theory.md §7.4 (b): unbonded restitution e = 0.316, 0.318, 0.355, 0.692 at
// v = 0.01, 0.1, 1, 10 m/s (r = 0.5 mm, ρ_s = 3310 kg/m³, a_k = 1.5e5 1/m), between the limits
// sqrt(1 − p_a) and sqrt(1 − p_b).
TEST(LiFjaerPlasticity, Eq3UnbondedRestitutionOfATwoBodyImpact) {
  const Params p;
  const double speeds[] = {0.01, 0.1, 1.0, 10.0};
  const double physics_md[] = {0.316, 0.318, 0.355, 0.692};
  for (int i = 0; i < 4; ++i) {
    const double e = impact_restitution(p, speeds[i], false);
    const double exact = exact_unbonded_restitution(p, speeds[i]);
    EXPECT_NEAR(e, exact, 1e-3 * exact) << "v = " << speeds[i];
    EXPECT_NEAR(e, physics_md[i], 1e-3) << "v = " << speeds[i];
    EXPECT_GT(e, std::sqrt(1.0 - p.p_a));
    EXPECT_LT(e, std::sqrt(1.0 - p.p_b));
  }
}

// Eq (7), docs/theory.md §7.4 (b): a bonded contact without the cement spring (E_b = 0) has the
// constant plastic fraction p_b, so e = sqrt(1 − p_b) = 0.837 at every speed.
TEST(LiFjaerPlasticity, Eq7BondedRestitutionIsSqrtOneMinusPb) {
  Params p;
  p.E_b = 0.0;
  p.s_t = p.s_c = p.C = 1e15;
  for (const double v : {0.1, 1.0, 10.0}) {
    EXPECT_NEAR(impact_restitution(p, v, true), std::sqrt(1.0 - p.p_b), 5e-4) << "v = " << v;
  }
}

// freeze_plasticity: the same impact is elastic, e = 1 (the eq 1 law conserves energy).
TEST(LiFjaerPlasticity, FrozenPlasticityGivesAnElasticImpact) {
  Params p;
  p.freeze_plasticity = true;
  EXPECT_NEAR(impact_restitution(p, 1.0, false), 1.0, 1e-4);
}
