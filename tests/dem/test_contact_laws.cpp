// Two-body verification cases with exact answers (docs/theory.md §7.4 (a), (b)) and objectivity.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/engine/simulation.hpp"
#include "dem_test_support.hpp"

using namespace grainwave::dem;

namespace {

constexpr double kRadius = 1e-3;
constexpr double kDensity = 2650.0;

Model two_spheres(PairLaw law) {
  Model m;
  m.radius = {kRadius, kRadius};
  m.density = {kDensity, kDensity};
  m.box.lo = Vec3::Constant(-0.01);
  m.box.hi = Vec3::Constant(0.01);
  grainwave::dem::testing::no_walls(m);
  m.pair_law = law;
  return m;
}

struct Impact {
  double contact_time = 0.0;
  double max_overlap = 0.0;
  double rebound_speed = 0.0;
};

// Head-on impact at approach speed v; contact start/end interpolated linearly in the gap.
Impact run_impact(PairLaw law, double v, double dt) {
  Simulation sim(two_spheres(law), {Vec3(-kRadius - 1e-6, 0, 0), Vec3(kRadius + 1e-6, 0, 0)});
  sim.controls().fixed_timestep = dt;
  sim.set_velocity(0, Vec3(0.5 * v, 0, 0));
  sim.set_velocity(1, Vec3(-0.5 * v, 0, 0));
  Impact out;
  double start = -1.0;
  double prev_u = 2 * kRadius - (sim.position(1) - sim.position(0)).norm();
  for (int s = 0; s < 10'000'000; ++s) {
    sim.step();
    const double u = 2 * kRadius - (sim.position(1) - sim.position(0)).norm();
    const double t = sim.time();
    out.max_overlap = std::max(out.max_overlap, u);
    if (prev_u <= 0.0 && u > 0.0) start = t - dt * u / (u - prev_u);
    if (prev_u > 0.0 && u <= 0.0 && start >= 0.0) {
      out.contact_time = (t - dt * u / (u - prev_u)) - start;
      out.rebound_speed = (sim.velocity(1) - sim.velocity(0)).norm();
      break;
    }
    prev_u = u;
  }
  return out;
}

double sphere_mass() {
  return kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
}

}  // namespace

// docs/theory.md §7.4 (a): F = k δ^p, p = 3/2, k = (4/3) E* sqrt(R*):
//   δ_max = ((p+1) m* v² / (2k))^{1/(p+1)},  t_c = (2 δ_max / v) sqrt(π) Γ(1 + 1/(p+1)) / Γ(1/2 +
//   1/(p+1)).
TEST(HertzImpact, ContactTimeAndMaxOverlapMatchAnalytic) {
  HertzMindlinLaw::Params hm{10e9, 0.2, 0.0, 1.0};
  const double v = 0.5;
  const double e_star = hm.youngs_modulus / (2 * (1 - hm.poisson_ratio * hm.poisson_ratio));
  const double k = 4.0 / 3.0 * e_star * std::sqrt(0.5 * kRadius);
  const double m_star = 0.5 * sphere_mass();
  const double p = 1.5;
  const double delta_max = std::pow((p + 1) * m_star * v * v / (2 * k), 1 / (p + 1));
  const double t_c = 2 * delta_max / v * std::sqrt(std::numbers::pi) *
                     std::tgamma(1 + 1 / (p + 1)) / std::tgamma(0.5 + 1 / (p + 1));
  EXPECT_NEAR(t_c * v / delta_max, 2.9433, 1e-4);  // the constant quoted in docs/theory.md
  const Impact r = run_impact(LawChoice<HertzMindlinLaw>{hm}, v, t_c / 4000);
  EXPECT_NEAR(r.max_overlap / delta_max, 1.0, 2e-4);
  EXPECT_NEAR(r.contact_time / t_c, 1.0, 2e-3);
  EXPECT_NEAR(r.rebound_speed / v, 1.0, 1e-3);  // e = 1: elastic
}

// Hertz–Mindlin with restitution e: Tsuji damping gives a rebound speed ratio close to e
// (the Tsuji form is calibrated so; LIGGGHTS' β formula is exact only for the linear spring).
TEST(HertzImpact, DampedReboundBelowApproach) {
  HertzMindlinLaw::Params hm{10e9, 0.2, 0.0, 0.5};
  const Impact r = run_impact(LawChoice<HertzMindlinLaw>{hm}, 0.5, 2e-9);
  EXPECT_GT(r.rebound_speed / 0.5, 0.40);
  EXPECT_LT(r.rebound_speed / 0.5, 0.60);
}

// docs/theory.md §7.4 (a)/(b): linear spring–dashpot, t_c = π / sqrt(k/m* − (γ/2m*)²), rebound e.
TEST(LinearImpact, RestitutionAndContactTimeMatchAnalytic) {
  for (double e : {1.0, 0.8, 0.5, 0.2}) {
    LinearLaw::Params lin{1e5, 0.0, 0.0, e};
    const double m_star = 0.5 * sphere_mass();
    const double zeta = LinearLaw::damping_ratio(e);
    const double omega0 = std::sqrt(lin.normal_stiffness / m_star);
    const double t_c = std::numbers::pi / (omega0 * std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)), e, 1e-12);
    const Impact r = run_impact(LawChoice<LinearLaw>{lin}, 0.2, t_c / 5000);
    EXPECT_NEAR(r.rebound_speed / 0.2, e, 2e-3) << "e = " << e;
    EXPECT_NEAR(r.contact_time / t_c, 1.0, 1e-3) << "e = " << e;
  }
}

// A loaded, sheared pair turned rigidly by 90° (tilt and twist) keeps |F_n| and |F_s| to
// round-off, and its shear force turns with it.
TEST(Objectivity, RigidRotationOfLoadedPairChangesNoForceMagnitude) {
  HertzMindlinLaw::Params hm{10e9, 0.2, 0.5, 1.0};
  Model m = two_spheres(LawChoice<HertzMindlinLaw>{hm});
  const double d = 2 * kRadius - 2e-6;  // 2 µm overlap
  Simulation sim(m, {Vec3(-0.5 * d, 0, 0), Vec3(0.5 * d, 0, 0)});
  const double dt = 1e-8;
  sim.controls().fixed_timestep = dt;
  // Shear the contact: j moves along y relative to i for a few steps (no slip: μ large).
  sim.set_velocity(1, Vec3(0, 0.05, 0));
  for (int s = 0; s < 20; ++s) {
    sim.evaluate_forces();
    sim.set_position(1, sim.position(1) + Vec3(0, 0.05 * dt, 0));
  }
  sim.set_velocity(1, Vec3::Zero());
  sim.evaluate_forces();
  const auto c0 = sim.contacts().at(0);
  ASSERT_GT(c0.shear_force.norm(), 1e-3 * c0.normal_force);
  // Rigid rotation about an axis oblique to the contact normal, in 2000 prescribed steps.
  const Vec3 axis = Vec3(0.3, 0.5, 0.8).normalized();
  const double total = std::numbers::pi / 2;
  const int steps = 2000;
  const Vec3 omega = axis * total / (steps * dt);
  const Vec3 x0 = sim.position(0), x1 = sim.position(1);
  for (int s = 1; s <= steps; ++s) {
    const Eigen::AngleAxisd rot(total * s / steps, axis);
    for (int id = 0; id < 2; ++id) {
      const Vec3 x = rot * (id == 0 ? x0 : x1);
      sim.set_position(id, x);
      sim.set_velocity(id, omega.cross(x));
      sim.set_spin(id, omega);
    }
    sim.evaluate_forces();
  }
  const auto c1 = sim.contacts().at(0);
  EXPECT_NEAR(c1.normal_force, c0.normal_force, 1e-10 * c0.normal_force);
  EXPECT_NEAR(c1.shear_force.norm(), c0.shear_force.norm(), 1e-10 * c0.shear_force.norm());
  const Vec3 expected = Eigen::AngleAxisd(total, axis) * c0.shear_force;
  EXPECT_LT((c1.shear_force - expected).norm(), 2e-3 * c0.shear_force.norm());
}

// Coulomb: a contact sheared far beyond μ F_n carries exactly μ F_n.
TEST(HertzMindlinLaw, ShearForceCappedAtCoulombLimit) {
  HertzMindlinLaw::Params hm{10e9, 0.2, 0.3, 1.0};
  HertzMindlinLaw::History h;
  ContactKinematics kin{Vec3::UnitX(), 1e-6, 0.0,          Vec3(0, 1e-5, 0),
                        Vec3::Zero(),  0.0,  Vec3::Zero(), 1e-3,
                        1e-3,          1e-5, 1e-8};
  const ContactResponse r = HertzMindlinLaw::compute(kin, hm, h);
  EXPECT_NEAR((r.force_on_j - r.normal_force * Vec3::UnitX()).norm(), 0.3 * r.normal_force,
              1e-12 * r.normal_force);
  EXPECT_GT(r.friction_dissipation, 0.0);
  // Hertz: F_n = (4/3) E* sqrt(R*) u^{3/2}.
  const double e_star = 10e9 / (2 * (1 - 0.04));
  EXPECT_NEAR(r.normal_force, 4.0 / 3.0 * e_star * std::sqrt(0.5e-3) * std::pow(1e-6, 1.5), 1e-9);
}

TEST(LawRegistry, NamesAndUnknownName) {
  const auto names = law_names<PairLaw>();
  EXPECT_NE(std::find(names.begin(), names.end(), "linear"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "hertz-mindlin"), names.end());
  EXPECT_EQ(law_name(law_by_name<PairLaw>("linear")), "linear");
  try {
    law_by_name<PairLaw>("hertz");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: linear, hertz-mindlin"), std::string::npos);
  }
}
