// Fjær's elastic / non-elastic model on CVODE (docs/theory.md §4): eq (24) along the hydrostatic
// path, the triaxial static modulus with and without term (b), the peak condition D γ = √σ_m,
// the unload–reload memory, and CVODE against a fine fixed-step RK4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analytic/fjaer_model.hpp"

namespace ga = grainwave::analytic;

namespace {

// docs/theory.md §4.5 indicative values: E_d = 3.0 + 2.2 sqrt(σ_m/MPa) GPa, ν_d = 0.18.
ga::DynamicModuli castlegate_dynamic() {
  return ga::DynamicModuli::power_law(3e9, 2.2e9, 1e6, 0.5, 0.18);
}

ga::FjaerModel castlegate(ga::FjaerParameters p = {}) {
  return ga::FjaerModel(p, castlegate_dynamic());
}

std::vector<ga::FjaerSample> plain(const ga::FjaerResult& r) {
  std::vector<ga::FjaerSample> out;
  for (const auto& s : r.samples) {
    if (s.event == ga::FjaerEvent::none) out.push_back(s);
  }
  return out;
}

const ga::FjaerSample& first_event(const ga::FjaerResult& r, ga::FjaerEvent e, int leg) {
  for (const auto& s : r.samples) {
    if (s.event == e && s.leg == leg) return s;
  }
  throw std::runtime_error("event not found");
}

}  // namespace

TEST(FjaerModel, HydrostaticPIsEquation24FromItsOwnModuli) {
  const ga::FjaerModel model = castlegate();
  const ga::FjaerResult r = model.run(ga::FjaerPath::hydrostatic(0.5e6, {20e6}, 2000));
  const std::vector<ga::FjaerSample> s = plain(r);
  for (const auto& x : s) {
    EXPECT_DOUBLE_EQ(x.chi_a, 1.0);
    EXPECT_NEAR(x.eps_z, x.eps_x, 1e-8 * x.eps_z);  // isotropic to the solver tolerance
    // Tangent K_static = dσ_m/dε_v: P = (1/K_s − 1/K_d)/3 exactly.
    EXPECT_NEAR(x.p_eq24, x.p, 1e-9 * x.p) << x.sigma_m;
    EXPECT_NEAR(x.k_dynamic, x.e_dynamic / (3 * (1 - 2 * 0.18)), 1e-6);
  }
  // The same from the recorded stress–strain curve, eq (14) by central differences.
  // Sample spacing 10 kPa: the central-difference error is below 2e-5 above 1 MPa.
  for (std::size_t i = 50; i + 1 < s.size(); i += 50) {
    const double k_static =
        (s[i + 1].sigma_m - s[i - 1].sigma_m) / (s[i + 1].eps_v - s[i - 1].eps_v);
    const double p = (1.0 / k_static - 1.0 / s[i].k_dynamic) / 3.0;
    EXPECT_NEAR(p, s[i].p, 2e-5 * s[i].p) << s[i].sigma_m;
  }
}

TEST(FjaerModel, TriaxialWithoutTermBHasStaticModulusOneOverDynamicComplianceplusP) {
  ga::FjaerParameters par;
  par.term_b = false;
  const ga::FjaerModel model = castlegate(par);
  const ga::FjaerResult r = model.run(ga::FjaerPath::triaxial(5e6, {0.01}, 400));
  EXPECT_TRUE(r.peaks.empty());
  const std::vector<ga::FjaerSample> s = plain(r);
  for (const auto& x : s) {
    const double expected = 1.0 / (1.0 / x.e_dynamic + x.p);
    EXPECT_NEAR(x.e_static, expected, 1e-9 * expected);
    // ν_s = ν_d E_s/E_d when q = 0 (§4.2).
    EXPECT_NEAR(x.nu_static, x.nu_dynamic * x.e_static / x.e_dynamic, 1e-9);
    EXPECT_DOUBLE_EQ(x.sigma_x, 5e6);
  }
  for (std::size_t i = 1; i + 1 < s.size(); i += 10) {
    const double e_fd = (s[i + 1].sigma_z - s[i - 1].sigma_z) / (s[i + 1].eps_z - s[i - 1].eps_z);
    const double expected = 1.0 / (1.0 / s[i].e_dynamic + s[i].p);
    EXPECT_NEAR(e_fd, expected, 1e-5 * expected);
  }
}

TEST(FjaerModel, StaticYoungsModulusVanishesWhereDGammaEqualsRootMeanStress) {
  const ga::FjaerParameters par;
  const ga::FjaerModel model = castlegate(par);
  for (double confining : {2e6, 5e6, 15e6}) {
    ga::FjaerPath path = ga::FjaerPath::triaxial(confining, {0.05}, 100);
    path.legs[0].stop_at_peak = true;
    const ga::FjaerResult r = model.run(path);
    ASSERT_EQ(r.peaks.size(), 1u) << confining;
    const ga::FjaerSample& peak = r.samples.back();
    ASSERT_EQ(peak.event, ga::FjaerEvent::peak);
    EXPECT_NEAR(par.d * peak.gamma / std::sqrt(peak.sigma_m), 1.0, 1e-8) << confining;
    EXPECT_NEAR(peak.q, 1.0, 1e-8);
    EXPECT_NEAR(peak.e_static, 0.0, 1e-6 * peak.e_dynamic);
    // Before the peak the static modulus is positive, and below the dynamic one.
    for (const auto& x : plain(r)) {
      EXPECT_GT(x.e_static, 0.0);
      EXPECT_LT(x.e_static, x.e_dynamic);
    }
  }
}

TEST(FjaerModel, HydrostaticUnloadReloadMemory) {
  const ga::FjaerModel model = castlegate();
  const ga::FjaerResult r = model.run(ga::FjaerPath::hydrostatic(0.5e6, {15e6, 8e6, 20e6}, 50));
  // χ = 0 at both reversals: the static modulus there is the dynamic one.
  for (int leg : {1, 2}) {
    const ga::FjaerSample& rev = first_event(r, ga::FjaerEvent::reversal, leg);
    EXPECT_EQ(rev.chi_a, 0.0);
    EXPECT_NEAR(rev.k_static, rev.k_dynamic, 1e-9 * rev.k_dynamic);
  }
  // Unloading: χ_u = κ_u |σ − σ_rev|/σ_rev.
  for (const auto& x : plain(r)) {
    if (x.leg == 1) {
      EXPECT_NEAR(x.chi_a, std::min(1.0, (15e6 - x.sigma_m) / 15e6), 1e-9);
    } else if (x.leg == 2 && x.sigma_m < 15e6) {
      EXPECT_NEAR(x.chi_a, (x.sigma_m - 8e6) / (15e6 - 8e6), 1e-9);
    }
  }
  // Virgin again exactly at the previous maximum, and virgin behaviour beyond it.
  const ga::FjaerSample& regained = first_event(r, ga::FjaerEvent::virgin_regained, 2);
  EXPECT_NEAR(regained.sigma_m, 15e6, 1e-6 * 15e6);
  std::vector<ga::FjaerSample> beyond;
  for (const auto& x : plain(r)) {
    if (x.leg == 2 && x.sigma_m > 15e6) beyond.push_back(x);
  }
  ASSERT_FALSE(beyond.empty());
  ga::FjaerPath monotonic = ga::FjaerPath::hydrostatic(0.5e6, {20e6});
  for (const auto& x : beyond) monotonic.legs[0].output_at.push_back(x.sigma_m);
  const auto virgin = plain(model.run(monotonic));
  ASSERT_EQ(virgin.size(), beyond.size());
  for (std::size_t i = 0; i < beyond.size(); ++i) {
    EXPECT_EQ(beyond[i].chi_a, 1.0);
    EXPECT_NEAR(beyond[i].k_static, virgin[i].k_static, 1e-8 * virgin[i].k_static);
  }
  // The cycle leaves a permanent (non-elastic) volumetric strain.
  EXPECT_GT(beyond.back().eps_v, virgin.back().eps_v);
}

TEST(FjaerModel, TriaxialUnloadReloadMemory) {
  const ga::FjaerParameters par;
  const ga::FjaerModel model = castlegate(par);
  // Pre-peak cycle: load to ε_z = 0.3 %, unload to 0.2 %, reload past the earlier maximum.
  const ga::FjaerResult r = model.run(ga::FjaerPath::triaxial(5e6, {0.003, 0.002, 0.006}, 40));
  for (int leg : {1, 2}) {
    const ga::FjaerSample& rev = first_event(r, ga::FjaerEvent::reversal, leg);
    EXPECT_EQ(rev.chi_a, 0.0);
    EXPECT_EQ(rev.chi_b, 0.0);
    EXPECT_NEAR(rev.e_static, rev.e_dynamic, 1e-9 * rev.e_dynamic);  // small oscillation = dynamic
  }
  const ga::FjaerSample& top = first_event(r, ga::FjaerEvent::reversal, 1);
  const ga::FjaerSample& regained = first_event(r, ga::FjaerEvent::virgin_regained, 2);
  EXPECT_NEAR(regained.sigma_z - regained.sigma_x, top.sigma_z - top.sigma_x, 1e-6 * top.sigma_z);
  bool checked = false;
  for (const auto& x : plain(r)) {
    if (x.leg != 2 || x.eps_z <= regained.eps_z) continue;
    EXPECT_EQ(x.chi_a, 1.0);
    EXPECT_EQ(x.chi_b, 1.0);
    // Virgin law: E_s = (1 − q)/(1/E_d + P) (§4.2 with χ = 1).
    EXPECT_NEAR(x.e_static, (1.0 - x.q) / (1.0 / x.e_dynamic + x.p), 1e-9 * x.e_dynamic);
    checked = true;
  }
  EXPECT_TRUE(checked);
}

TEST(FjaerModel, PreconsolidatedStartReloadsToThePreconsolidationStress) {
  const ga::FjaerModel model = castlegate();
  ga::FjaerPath path = ga::FjaerPath::hydrostatic(5e6, {15e6}, 50);
  path.start.preconsolidation = 10e6;
  const ga::FjaerResult r = model.run(path);
  EXPECT_EQ(r.samples.front().chi_a, 0.0);
  EXPECT_NEAR(first_event(r, ga::FjaerEvent::virgin_regained, 0).sigma_m, 10e6, 10.0);
}

TEST(FjaerModel, CvodeMatchesFineFixedStepRk4) {
  const ga::FjaerModel model = castlegate();
  ga::FjaerSolverOptions rk4;
  rk4.method = ga::FjaerSolverOptions::Method::rk4;
  rk4.rk4_steps_per_sample = 400;
  ga::FjaerSolverOptions cvode;
  cvode.relative_tolerance = 1e-11;
  const std::vector<ga::FjaerPath> paths{
      ga::FjaerPath::hydrostatic(0.5e6, {15e6, 8e6, 20e6}, 20),
      // Through a cycle, a peak and into softening.
      ga::FjaerPath::triaxial(5e6, {0.003, 0.002, 0.0085}, 20),
      ga::FjaerPath::uniaxial_strain(5e6, {0.006, 0.004, 0.01}, 20)};
  for (const ga::FjaerPath& path : paths) {
    const auto a = plain(model.run(path, cvode));
    const auto b = plain(model.run(path, rk4));
    ASSERT_EQ(a.size(), b.size());
    double stress_scale = 0.0, strain_scale = 0.0;
    for (const auto& x : a) {
      stress_scale = std::max({stress_scale, std::abs(x.sigma_z), std::abs(x.sigma_x)});
      strain_scale = std::max({strain_scale, std::abs(x.eps_z), std::abs(x.eps_x)});
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i].sigma_z, b[i].sigma_z, 1e-6 * stress_scale) << i;
      EXPECT_NEAR(a[i].sigma_x, b[i].sigma_x, 1e-6 * stress_scale) << i;
      EXPECT_NEAR(a[i].eps_z, b[i].eps_z, 1e-6 * strain_scale) << i;
      EXPECT_NEAR(a[i].eps_x, b[i].eps_x, 1e-6 * strain_scale) << i;
    }
  }
}

TEST(FjaerModel, ElasticLimitsAndUniaxialStrain) {
  ga::FjaerParameters off;
  off.term_a = false;
  off.term_b = false;
  const ga::FjaerModel elastic = castlegate(off);
  for (const auto& x : plain(elastic.run(ga::FjaerPath::triaxial(5e6, {0.004}, 20)))) {
    EXPECT_NEAR(x.e_static, x.e_dynamic, 1e-9 * x.e_dynamic);
    EXPECT_NEAR(x.nu_static, x.nu_dynamic, 1e-9);
  }
  for (const auto& x : plain(elastic.run(ga::FjaerPath::uniaxial_strain(5e6, {0.004}, 20)))) {
    EXPECT_NEAR(x.h_static, x.h_dynamic, 1e-9 * x.h_dynamic);
    EXPECT_NEAR(x.nu_static, x.nu_dynamic, 1e-9);  // eq (21) recovers ν for an elastic solid
  }
  const ga::FjaerModel model = castlegate();
  for (const auto& x : plain(model.run(ga::FjaerPath::uniaxial_strain(5e6, {0.008}, 20)))) {
    EXPECT_EQ(x.eps_x, 0.0);
    EXPECT_LT(x.h_static, x.h_dynamic);
    EXPECT_GT(x.sigma_z, x.sigma_x);
  }
}

TEST(FjaerModel, DynamicModuliFromATableAndFromEmt) {
  // A table sampled from the formula gives the same path to interpolation accuracy.
  std::vector<double> s, e, nu;
  for (int i = 0; i <= 80; ++i) {
    s.push_back(0.25e6 * i);
    e.push_back(3e9 + 2.2e9 * std::sqrt(s.back() / 1e6));
    nu.push_back(0.18);
  }
  const ga::FjaerModel tabled(ga::FjaerParameters{}, ga::DynamicModuli::table(s, e, nu));
  const ga::FjaerModel formula = castlegate();
  const auto a = plain(tabled.run(ga::FjaerPath::triaxial(5e6, {0.005}, 10)));
  const auto b = plain(formula.run(ga::FjaerPath::triaxial(5e6, {0.005}, 10)));
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i].sigma_z, b[i].sigma_z, 1e-4 * b[i].sigma_z);
  // From an EMT model: E_d, ν_d are the model's at P = σ_m.
  const ga::GrainProperties grain{41e9, 0.1, 3310};
  const ga::PackProperties pack{0.39, ga::Coordination::constant(5.0)};
  const ga::FjaerModel emt(ga::FjaerParameters{},
                           ga::DynamicModuli::from_emt(ga::Power2Bonded{}, grain, pack));
  for (const auto& x : plain(emt.run(ga::FjaerPath::hydrostatic(1e6, {15e6}, 5)))) {
    const auto m = ga::effective_moduli(ga::Power2Bonded{}, grain, pack, x.sigma_m);
    EXPECT_NEAR(x.e_dynamic, m.youngs_modulus, 1e-9 * m.youngs_modulus);
    EXPECT_NEAR(x.k_dynamic, m.bulk_modulus, 1e-9 * m.bulk_modulus);
  }
}

TEST(FjaerModel, TriaxialSummaryE50AndNu50) {
  const ga::FjaerModel model = castlegate();
  const ga::TriaxialSummary t = ga::triaxial_summary(model, 5e6, 0.05);
  ASSERT_TRUE(t.peak_found);
  // Independent: dense sampling of the pre-peak branch, linear interpolation at half the peak
  // differential stress.
  ga::FjaerPath path = ga::FjaerPath::triaxial(5e6, {0.05}, 20000);
  path.legs[0].stop_at_peak = true;
  const auto s = plain(model.run(path));
  const double half = 0.5 * (t.peak.sigma_z - t.peak.sigma_x);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double d0 = s[i - 1].sigma_z - s[i - 1].sigma_x, d1 = s[i].sigma_z - s[i].sigma_x;
    if (d0 <= half && d1 > half) {
      const double w = (half - d0) / (d1 - d0);
      EXPECT_NEAR(t.e50, s[i - 1].e_static + w * (s[i].e_static - s[i - 1].e_static), 1e-5 * t.e50);
      EXPECT_NEAR(t.nu50, s[i - 1].nu_static + w * (s[i].nu_static - s[i - 1].nu_static), 1e-5);
    }
  }
  EXPECT_GT(t.e50, 0.0);
}

TEST(FjaerModel, RejectsBadInputAndLeavingTheDomain) {
  const ga::FjaerModel model = castlegate();
  EXPECT_THROW(model.run(ga::FjaerPath::hydrostatic(-1e6, {10e6})), std::invalid_argument);
  EXPECT_THROW(model.run(ga::FjaerPath::hydrostatic(1e6, {})), std::invalid_argument);
  ga::FjaerPath outside = ga::FjaerPath::triaxial(5e6, {0.004});
  outside.legs[0].output_at = {0.002, 0.005};
  EXPECT_THROW(model.run(outside), std::invalid_argument);
  ga::FjaerParameters negative;
  negative.inv_p0 = -1e9;  // 1/P < 0 at low stress
  EXPECT_THROW(castlegate(negative).run(ga::FjaerPath::hydrostatic(0.1e6, {10e6})),
               std::domain_error);
  ga::FjaerParameters bad;
  bad.kappa_u = 0.0;
  EXPECT_THROW(castlegate(bad), std::invalid_argument);
  // Far past the peak the softening branch drives the axial stress into tension: a clear
  // domain error (not a solver failure).
  EXPECT_THROW(model.run(ga::FjaerPath::triaxial(5e6, {0.05})), std::domain_error);
}
