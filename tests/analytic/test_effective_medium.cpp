// Effective-medium identities of docs/theory.md §3.3–3.6, the general affine average and the
// polydisperse contact-list estimate, and the velocity–stress exponents.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "analytic/contact_laws.hpp"
#include "analytic/effective_medium.hpp"
#include "analytic/fits.hpp"

namespace ga = grainwave::analytic;
using std::numbers::pi;

namespace {

const ga::GrainProperties kGrain{41e9, 0.1, 3310.0};  // Table 1 grains
const ga::PackProperties kPack{0.39, ga::Coordination::constant(6.0)};

void expect_rel(double actual, double expected, double tol, const char* what) {
  EXPECT_NEAR(actual, expected, tol * std::abs(expected)) << what;
}

std::vector<double> pressures() {
  std::vector<double> p;
  for (int i = 0; i <= 30; ++i) p.push_back(1e6 * std::pow(10.0, i / 15.0));  // 1–100 MPa
  return p;
}

}  // namespace

TEST(EffectiveMedium, WaltonRoughIsHertzMindlinAndBulkModuliAgree) {
  // Identities of §3.3: B = (1 − ν)/(2πG), A = ν/(2πG), (5B + A)/(2B + A) = (5 − 4ν)/(2 − ν).
  for (double nu : {-0.2, 0.0, 0.1, 0.25, 0.45}) {
    const ga::GrainProperties grain{41e9, nu, 2650.0};
    for (double p : {0.5e6, 10e6, 80e6}) {
      const auto hm = ga::effective_moduli(ga::HertzMindlin{}, grain, kPack, p);
      const auto wr = ga::effective_moduli(ga::Walton{1.0}, grain, kPack, p);
      const auto ws = ga::effective_moduli(ga::Walton{0.0}, grain, kPack, p);
      const auto hs = ga::effective_moduli(ga::HertzMindlin{0.0}, grain, kPack, p);
      expect_rel(wr.bulk_modulus, hm.bulk_modulus, 1e-12, "K_W rough = K_HM");
      expect_rel(ws.bulk_modulus, hm.bulk_modulus, 1e-12, "K_W smooth = K_HM");
      expect_rel(wr.shear_modulus, hm.shear_modulus, 1e-12, "G_W rough = G_HM");
      expect_rel(ws.shear_modulus, 0.6 * hm.bulk_modulus, 1e-12, "G_W smooth = 3K/5");
      expect_rel(hs.shear_modulus, ws.shear_modulus, 1e-12, "HM f = 0 is the smooth limit");
      expect_rel(hm.shear_modulus, 0.6 * hm.bulk_modulus * (5 - 4 * nu) / (2 - nu), 1e-12,
                 "G_HM = (3/5) K (5 − 4ν)/(2 − ν)");
      // The weighted shear factor interpolates linearly, and matches HM's reduced factor.
      const auto w = ga::effective_moduli(ga::Walton{0.3}, grain, kPack, p);
      const auto h = ga::effective_moduli(ga::HertzMindlin{0.3}, grain, kPack, p);
      expect_rel(w.shear_modulus, 0.3 * wr.shear_modulus + 0.7 * ws.shear_modulus, 1e-12, "f");
      expect_rel(w.shear_modulus, h.shear_modulus, 1e-12, "Walton f = HM f");
    }
  }
}

TEST(EffectiveMedium, AffineAverageOfHertzMindlinPairsIsHertzMindlin) {
  // Independent route: mean force (3.1) → Hertz overlap → Hertz/Mindlin pair stiffnesses of the
  // contact laws → affine average (§3.5). Must reproduce K_HM and G_HM exactly.
  const double r = 0.37e-3;  // any radius: it cancels
  for (double c : {4.5, 6.0, 9.0}) {
    for (double p : {1e6, 15e6}) {
      const ga::PackProperties pack{0.39, ga::Coordination::constant(c)};
      const ga::HertzPair pair =
          ga::HertzPair::identical(kGrain.shear_modulus, kGrain.poisson_ratio, r);
      const double f = ga::mean_contact_force(p, r, c, pack.porosity);
      const double delta = ga::hertz_overlap_for_force(pair, f);
      const ga::AffineModuli affine =
          ga::affine_moduli(ga::hertz_normal_stiffness(pair, delta),
                            ga::mindlin_tangential_stiffness(pair, delta), r, c, pack.porosity);
      const auto hm = ga::effective_moduli(ga::HertzMindlin{}, kGrain, pack, p);
      expect_rel(affine.bulk_modulus, hm.bulk_modulus, 1e-12, "K_aff = K_HM");
      expect_rel(affine.shear_modulus, hm.shear_modulus, 1e-12, "G_aff = G_HM");
    }
  }
}

TEST(EffectiveMedium, DigbyTendsToTheHertzLimitAsTheBondVanishes) {
  // a → 0: b → the Hertz contact radius, so K_D → K_HM, and S_τ ∝ a → 0, so G_D → (3/5)K_HM,
  // the Walton-smooth value (docs/theory.md does not spell the limit out; derived here). Expanding
  // the cubic, d = d0 − a²/(2 d0) + ..., so b² = d² + a² = d0² + O(a⁴): K approaches K_HM at
  // fourth order in a, G (through S_τ ∝ a) at first order.
  const double p = 10e6;
  const auto hm = ga::effective_moduli(ga::HertzMindlin{}, kGrain, kPack, p);
  const auto ws = ga::effective_moduli(ga::Walton{0.0}, kGrain, kPack, p);
  const auto d0 = ga::effective_moduli(ga::Digby{0.0}, kGrain, kPack, p);
  expect_rel(d0.bulk_modulus, hm.bulk_modulus, 1e-12, "K_D(a=0) = K_HM");
  expect_rel(d0.shear_modulus, ws.shear_modulus, 1e-12, "G_D(a=0) = G_Walton,smooth");
  auto errors = [&](double a) {
    const auto d = ga::effective_moduli(ga::Digby{a}, kGrain, kPack, p);
    return std::array<double, 2>{d.bulk_modulus / hm.bulk_modulus - 1.0,
                                 d.shear_modulus / ws.shear_modulus - 1.0};
  };
  const auto coarse = errors(4e-3);
  const auto fine = errors(4e-4);
  EXPECT_GT(coarse[0], 0.0);
  EXPECT_GT(coarse[1], 0.0);
  EXPECT_NEAR(coarse[0] / fine[0], 1e4, 0.05e4) << "K: fourth order in a";
  EXPECT_NEAR(coarse[1] / fine[1], 10.0, 0.05) << "G: first order in a";
}

TEST(EffectiveMedium, Power2UnbondedClosedForms) {
  // §3.6: K = (2/3) sqrt(C(1−φ) k_c P/π), G = (3/5)K(1 + 3/(4 b_ub)), ν = (3 − 2g)/(2(3 + g)).
  const ga::Power2Unbonded model{1.5e5, 0.5e-3, 5.0};
  const double k_c = model.a_k * kGrain.shear_modulus * pi * model.mean_radius /
                     (2.0 * (1.0 - kGrain.poisson_ratio));
  const double c = 6.0, phi = 0.39;
  for (double p : {1e6, 10e6, 30e6}) {
    const auto m = ga::effective_moduli(model, kGrain, kPack, p);
    const double k = 2.0 / 3.0 * std::sqrt(c * (1 - phi) * k_c * p / pi);
    expect_rel(m.bulk_modulus, k, 1e-12, "K");
    // Second form: (2/3) sqrt(C(1−φ) a_k R G_s P/(2(1−ν_s))).
    expect_rel(m.bulk_modulus,
               2.0 / 3.0 *
                   std::sqrt(c * (1 - phi) * model.a_k * model.mean_radius * kGrain.shear_modulus *
                             p / (2 * (1 - kGrain.poisson_ratio))),
               1e-12, "K, second form");
    expect_rel(m.shear_modulus, 0.6 * k * (1.0 + 3.0 / 20.0), 1e-12, "G = 0.69 K");
    const double g = m.shear_modulus / m.bulk_modulus;
    expect_rel(m.poisson_ratio, (3 - 2 * g) / (2 * (3 + g)), 1e-12, "nu");
    EXPECT_NEAR(m.poisson_ratio, 0.22, 0.005);
    const double rho = (1 - phi) * kGrain.density;
    const double scale = std::pow(c * (1 - phi) * k_c * p / pi, 0.25);
    expect_rel(m.vp, std::sqrt(2.0 / 3.0 * (1 + 4 * g / 3) / rho) * scale, 1e-12, "Vp");
    expect_rel(m.vs, std::sqrt(2.0 / 3.0 * g / rho) * scale, 1e-12, "Vs");
  }
}

TEST(EffectiveMedium, Power2BondedClosedForms) {
  const ga::Power2Bonded model{1.5e5, 0.5e-3, 4e9, 2.0};
  const double r = model.mean_radius;
  const double k_c =
      model.a_k * kGrain.shear_modulus * pi * r / (2.0 * (1.0 - kGrain.poisson_ratio));
  const double k_b = model.bond_modulus * pi * r / 2.0;
  const double c = 6.0, phi = 0.39;
  for (double p : {0.0, 1e6, 10e6}) {
    const auto m = ga::effective_moduli(model, kGrain, kPack, p);
    const double f = 4 * pi * r * r * p / (c * (1 - phi));
    const double k_n = std::sqrt(k_b * k_b + 4 * k_c * f);
    const double k_t = (k_n + k_b) / (2 * model.b_b);
    expect_rel(m.bulk_modulus, c * (1 - phi) * k_n / (6 * pi * r), 1e-12, "K");
    expect_rel(m.shear_modulus, c * (1 - phi) * (k_n + 1.5 * k_t) / (10 * pi * r), 1e-12, "G");
  }
}

TEST(EffectiveMedium, ExponentsRecoveredByFitsOnGeneratedCurves) {
  // Hertz: K ∝ P^{1/3}, V ∝ P^{1/6}; power-2 unbonded: K ∝ P^{1/2}, V ∝ P^{1/4} (§3.6).
  struct Case {
    ga::EmtModel model;
    double modulus_exponent;
  };
  const std::vector<Case> cases{
      {ga::HertzMindlin{}, 1.0 / 3.0}, {ga::Walton{0.0}, 1.0 / 3.0}, {ga::Power2Unbonded{}, 0.5}};
  const std::vector<double> p = pressures();
  for (const Case& c : cases) {
    std::vector<double> k, g, vp, vs;
    for (const auto& m : ga::effective_moduli(c.model, kGrain, kPack, p)) {
      k.push_back(m.bulk_modulus);
      g.push_back(m.shear_modulus);
      vp.push_back(m.vp);
      vs.push_back(m.vs);
    }
    const std::string name = ga::emt_model_name(c.model);
    EXPECT_NEAR(ga::fit_power_law(p, k).exponent, c.modulus_exponent, 1e-6) << name;
    EXPECT_NEAR(ga::fit_power_law(p, g).exponent, c.modulus_exponent, 1e-6) << name;
    EXPECT_NEAR(ga::fit_power_law(p, vp).exponent, c.modulus_exponent / 2, 1e-6) << name;
    EXPECT_NEAR(ga::fit_power_law(p, vs).exponent, c.modulus_exponent / 2, 1e-6) << name;
    const ga::StressExponents e = ga::stress_exponents(c.model, kGrain, kPack, 7e6);
    EXPECT_NEAR(e.bulk, c.modulus_exponent, 1e-15) << name;
    EXPECT_NEAR(e.shear, c.modulus_exponent, 1e-15) << name;
    EXPECT_NEAR(e.vp, c.modulus_exponent / 2, 1e-15) << name;
    EXPECT_NEAR(e.vs, c.modulus_exponent / 2, 1e-15) << name;
  }
}

TEST(EffectiveMedium, AnalyticLocalExponentsMatchNumericalLogSlopes) {
  // Models that are not power laws (bonded, Digby) and a pressure-dependent coordination number
  // (Z − Z_c ∝ P^{1/4}, docs/theory.md §3.7).
  const ga::PackProperties varying{0.39, ga::Coordination::power_law(4.5, 1.2, 1e6, 0.25)};
  const std::vector<ga::EmtModel> models{ga::HertzMindlin{}, ga::Digby{0.02}, ga::Power2Unbonded{},
                                         ga::Power2Bonded{}, ga::Walton{0.5}};
  for (const ga::PackProperties* pack : {&kPack, &varying}) {
    for (const ga::EmtModel& model : models) {
      for (double p : {0.3e6, 5e6, 40e6}) {
        const double h = 1e-4;
        const auto up = ga::effective_moduli(model, kGrain, *pack, p * std::exp(h));
        const auto dn = ga::effective_moduli(model, kGrain, *pack, p * std::exp(-h));
        auto slope = [&](double a, double b) { return (std::log(a) - std::log(b)) / (2 * h); };
        const ga::StressExponents e = ga::stress_exponents(model, kGrain, *pack, p);
        const std::string name = ga::emt_model_name(model);
        EXPECT_NEAR(e.bulk, slope(up.bulk_modulus, dn.bulk_modulus), 1e-6) << name << " " << p;
        EXPECT_NEAR(e.shear, slope(up.shear_modulus, dn.shear_modulus), 1e-6) << name;
        EXPECT_NEAR(e.vp, slope(up.vp, dn.vp), 1e-6) << name;
        EXPECT_NEAR(e.vs, slope(up.vs, dn.vs), 1e-6) << name;
      }
    }
  }
}

TEST(EffectiveMedium, CoordinationAsAFunctionOfPressure) {
  const std::vector<double> p{0.0, 5e6, 15e6};
  const std::vector<double> c{5.0, 5.5, 6.5};
  const ga::PackProperties pack{0.39, ga::Coordination::table(p, c)};
  const auto m = ga::effective_moduli(ga::HertzMindlin{}, kGrain, pack, 5e6);
  EXPECT_DOUBLE_EQ(m.coordination, 5.5);
  const ga::PackProperties fixed{0.39, ga::Coordination::constant(5.5)};
  EXPECT_DOUBLE_EQ(m.bulk_modulus,
                   ga::effective_moduli(ga::HertzMindlin{}, kGrain, fixed, 5e6).bulk_modulus);
}

TEST(EffectiveMedium, AffineEstimateOfAnFccContactListIsTheLatticeResult) {
  // docs/theory.md §7.4(f): C11 = 2(k_n + k_t)/a_c, C12 = (k_n − k_t)/a_c, C44 = (k_n + k_t)/a_c,
  // a_c = 2√2 R; example k_n = 1e7, k_t = 3e6, R = 0.5 mm: 18.4, 4.95, 9.19 GPa.
  const double k_n = 1e7, k_t = 3e6, r = 0.5e-3;
  const double a_c = 2.0 * std::sqrt(2.0) * r;
  std::vector<ga::AffineContact> contacts;
  // Six contacts per particle (each pair once): normals (±1, ±1, 0)/√2 up to sign.
  const double s = 1.0 / std::sqrt(2.0);
  for (auto n : std::vector<std::array<double, 3>>{
           {s, s, 0}, {s, -s, 0}, {s, 0, s}, {s, 0, -s}, {0, s, s}, {0, s, -s}}) {
    contacts.push_back({k_n, k_t, 2.0 * r, n});
  }
  const double volume = a_c * a_c * a_c / 4.0;  // per particle
  const ga::AffineEstimate e = ga::affine_estimate(contacts, volume);
  EXPECT_NEAR(e.stiffness(0, 0), 2 * (k_n + k_t) / a_c, 1e-6 * e.stiffness(0, 0));
  EXPECT_NEAR(e.stiffness(0, 1), (k_n - k_t) / a_c, 1e-6 * e.stiffness(0, 0));
  EXPECT_NEAR(e.stiffness(3, 3), (k_n + k_t) / a_c, 1e-6 * e.stiffness(0, 0));
  EXPECT_NEAR(e.stiffness(0, 3), 0.0, 1e-9 * e.stiffness(0, 0));
  EXPECT_NEAR(e.stiffness(0, 0) / 1e9, 18.4, 0.05);
  EXPECT_NEAR(e.stiffness(0, 1) / 1e9, 4.95, 0.005);
  EXPECT_NEAR(e.stiffness(3, 3) / 1e9, 9.19, 0.005);
  EXPECT_TRUE(e.stiffness.isApprox(e.stiffness.transpose()));
  // Isotropic projections (Voigt averages of the cubic tensor).
  const double c11 = e.stiffness(0, 0), c12 = e.stiffness(0, 1), c44 = e.stiffness(3, 3);
  EXPECT_NEAR(e.bulk_modulus, (c11 + 2 * c12) / 3, 1e-9 * c11);
  EXPECT_NEAR(e.shear_modulus, (c11 - c12 + 3 * c44) / 5, 1e-9 * c11);
}

TEST(EffectiveMedium, AffineEstimateOfAnIsotropicPackMatchesTheIdenticalSphereFormula) {
  // A contact list of identical spheres with a (numerically) isotropic fabric: Fibonacci-sphere
  // normals. K_aff = C(1−φ)k_n/(6πR), G_aff = C(1−φ)(k_n + 1.5k_t)/(10πR) (§3.5).
  const double k_n = 2e7, k_t = 4e6, r = 0.5e-3, c = 5.0, phi = 0.39;
  const int n_particles = 2000;
  const int n_contacts = static_cast<int>(n_particles * c / 2);
  const double volume = n_particles * 4.0 / 3.0 * pi * r * r * r / (1 - phi);
  std::vector<ga::AffineContact> contacts;
  const double golden = pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n_contacts; ++i) {
    const double z = 1.0 - (i + 0.5) / n_contacts;  // one hemisphere: each pair once
    const double rho = std::sqrt(1 - z * z);
    contacts.push_back(
        {k_n, k_t, 2 * r, {rho * std::cos(golden * i), rho * std::sin(golden * i), z}});
  }
  const ga::AffineEstimate e = ga::affine_estimate(contacts, volume);
  const ga::AffineModuli expected = ga::affine_moduli(k_n, k_t, r, c, phi);
  EXPECT_NEAR(e.bulk_modulus, expected.bulk_modulus, 1e-12 * expected.bulk_modulus);
  EXPECT_NEAR(e.shear_modulus, expected.shear_modulus, 1e-12 * expected.shear_modulus);
  // The full tensor is isotropic to the fabric's accuracy: C11 = K + 4G/3, C44 = G.
  EXPECT_NEAR(e.stiffness(2, 2), expected.bulk_modulus + 4 * expected.shear_modulus / 3,
              2e-3 * e.stiffness(2, 2));
  EXPECT_NEAR(e.stiffness(4, 4), expected.shear_modulus, 2e-3 * expected.shear_modulus);
}

TEST(EffectiveMedium, RejectsBadInputs) {
  EXPECT_THROW(
      ga::effective_moduli(ga::HertzMindlin{}, kGrain, {1.0, ga::Coordination::constant(6)}, 1e6),
      std::invalid_argument);
  EXPECT_THROW(
      ga::effective_moduli(ga::HertzMindlin{}, kGrain, {0.0, ga::Coordination::constant(6)}, 1e6),
      std::invalid_argument);
  EXPECT_THROW(ga::effective_moduli(ga::HertzMindlin{}, kGrain, kPack, -1.0),
               std::invalid_argument);
  EXPECT_THROW(ga::effective_moduli(ga::HertzMindlin{}, {41e9, 0.5, 2650}, kPack, 1e6),
               std::invalid_argument);
  EXPECT_THROW(
      ga::effective_moduli(ga::HertzMindlin{}, kGrain, {0.39, ga::Coordination::constant(0)}, 1e6),
      std::invalid_argument);
  EXPECT_THROW(ga::effective_moduli(ga::Digby{-0.1}, kGrain, kPack, 1e6), std::invalid_argument);
  EXPECT_FALSE(ga::emt_model_from_name("hertz").has_value());
  for (const std::string& name : ga::emt_model_names()) {
    const auto model = ga::emt_model_from_name(name);
    ASSERT_TRUE(model.has_value()) << name;
    EXPECT_EQ(ga::emt_model_name(*model), name);
  }
}

TEST(EffectiveMedium, GrainConstantsFromBulkAndShear) {
  const auto quartz = ga::GrainProperties::from_bulk_and_shear(37e9, 44e9, 2650);
  EXPECT_NEAR(quartz.poisson_ratio, (3 * 37.0 - 2 * 44.0) / (2 * (3 * 37.0 + 44.0)), 1e-15);
  EXPECT_NEAR(quartz.bulk_modulus(), 37e9, 1e-3);
  EXPECT_NEAR(quartz.lame_lambda(), 37e9 - 2.0 / 3.0 * 44e9, 1e-3);
}
