// Energies of the Li–Fjær law (dem/laws/li_fjaer_law.hpp, docs/theory.md §1): the stored elastic
// energy in closed form for each state (eqs 1, 6, 10, the shear springs of eqs 4, 8, 11, the
// bending springs after eq 8b and of eq 12), and, on one contact driven through prescribed
// displacements, work in = stored + dissipated (plastic eqs 3, 7, 8a; Coulomb slip eqs 5, 13;
// bond failure eq 9), with the work integrated by the trapezoidal rule.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "dem/laws/li_fjaer_law.hpp"
#include "tests/dem/li_fjaer_test_contact.hpp"

namespace {

using grainwave::dem::BondFailure;
using grainwave::dem::ContactKinematics;
using grainwave::dem::ContactResponse;
using grainwave::dem::LiFjaerLaw;
using grainwave::dem::Vec3;
using Params = LiFjaerLaw::Params;
using History = LiFjaerLaw::History;
using State = LiFjaerLaw::State;

using namespace grainwave::dem::li_fjaer_testing;

// One contact driven along straight legs between waypoints (u_n, u_s, θ): the work done on it
// (trapezoidal: the mean of the step's old and new force times the step's displacement) and the
// law's own accounts of what it stored and dissipated.
struct Drive {
  Params params;
  History history;
  double overlap = 0.0, shear = 0.0, theta = 0.0;
  double normal_force = 0.0;
  Vec3 shear_force = Vec3::Zero(), moment = Vec3::Zero();
  double work = 0.0, plastic = 0.0, friction = 0.0, bond_failure = 0.0;
  std::vector<BondFailure> failures;

  void to(double u_n, double u_s, double th, int steps) {
    const double du_n = (u_n - overlap) / steps, du_s = (u_s - shear) / steps,
                 dth = (th - theta) / steps;
    for (int i = 0; i < steps; ++i) {
      overlap += du_n;
      shear += du_s;
      theta += dth;
      const ContactResponse r =
          LiFjaerLaw::compute(kinematics(overlap, du_n, du_s, dth), params, history);
      // Work on the contact: F_n du_n (compression > 0), −F_s · du_s and −M · dθ (the stored
      // F_s and M act on j against its relative displacement and rotation).
      const Vec3 new_shear = r.force_on_j - r.normal_force * kNormal;
      work += 0.5 * (normal_force + r.normal_force) * du_n -
              0.5 * (shear_force + new_shear).dot(du_s * kShearAxis) -
              0.5 * (moment + r.moment_on_j).dot(dth * kBendAxis);
      normal_force = r.normal_force;
      shear_force = new_shear;
      moment = r.moment_on_j;
      plastic += r.plastic_dissipation;
      friction += r.friction_dissipation;
      bond_failure += r.bond_failure_energy;
      if (r.failure != BondFailure::none) failures.push_back(r.failure);
    }
  }
  double stored() const { return LiFjaerLaw::elastic_energy(kinematics(overlap), params, history); }
  // Work in − (stored + dissipated), relative to the work.
  double imbalance() const {
    return (work - stored() - plastic - friction - bond_failure) / std::abs(work);
  }
};

}  // namespace

// Eq (1) and eqs (4), (10)-(12): U = k δ³/3 + |F_s|²/(2 k_s) (+ |M|²/(2 k_m) when broken), k_s =
// k δ/b; zero with the crack open (δ <= 0).
TEST(LiFjaerEnergy, StoredEnergyOfUnbondedAndBrokenContactsInClosedForm) {
  const Params p;
  const Constants c = constants(p);
  History h;
  h.plastic_overlap = 2e-6;
  h.shear_force = Vec3(0.0, 0.3, 0.4);  // |F_s| = 0.5 N
  const double delta = 3e-6;
  const double u = h.plastic_overlap + delta;
  const double unbonded =
      c.k_c * delta * delta * delta / 3.0 + 0.25 * p.b_ub / (2.0 * c.k_c * delta);
  EXPECT_NEAR(LiFjaerLaw::elastic_energy(kinematics(u), p, h), unbonded, 1e-12 * unbonded);
  h.state = State::broken;
  h.moment = Vec3(2e-5, 0.0, 0.0);
  const double k_m = p.h_w * c.r_s * c.r_s / 4.0 * c.k_cbroken * delta;  // eq (12)
  const double broken = c.k_cbroken * delta * delta * delta / 3.0 +
                        0.25 * p.b_broken / (2.0 * c.k_cbroken * delta) + 4e-10 / (2.0 * k_m);
  EXPECT_NEAR(LiFjaerLaw::elastic_energy(kinematics(u), p, h), broken, 1e-12 * broken);
  h = History{};
  h.plastic_overlap = 2e-6;
  EXPECT_EQ(LiFjaerLaw::elastic_energy(kinematics(1e-6), p, h), 0.0);  // δ < 0: open
}

// Eqs (6), (8b) and the bond's bending spring: U = k_c δ⁺³/3 + k_b δ²/2 + |F_s|²/(2 k_s) +
// |M|²/(2 k_m), k_s = (k_c δ⁺ + k_b)/b_b, k_m = (r_s²/4) k_b; the cement alone in tension.
TEST(LiFjaerEnergy, StoredEnergyOfABondInClosedFormInCompressionAndTension) {
  const Params p;
  const Constants c = constants(p);
  History h;
  h.state = State::bonded;
  h.plastic_overlap = 1e-6;
  h.shear_force = Vec3(0.6, 0.0, 0.8);  // |F_s| = 1 N
  h.moment = Vec3(0.0, 3e-5, 0.0);
  const double k_m = c.r_s * c.r_s / 4.0 * c.k_b;
  for (double delta : {2e-6, -0.5e-6}) {
    const double dp = std::max(delta, 0.0);
    const double k_s = (c.k_c * dp + c.k_b) / p.b_b;
    const double expected = c.k_c * dp * dp * dp / 3.0 + 0.5 * c.k_b * delta * delta +
                            1.0 / (2.0 * k_s) + 9e-10 / (2.0 * k_m);
    EXPECT_NEAR(LiFjaerLaw::elastic_energy(kinematics(h.plastic_overlap + delta), p, h), expected,
                1e-12 * expected)
        << "delta " << delta;
  }
}

// Eq (6) with plasticity frozen: the stored energy is the work of the elastic loading, so loading
// and unloading return every joule (trapezoidal work, second order in the step).
TEST(LiFjaerEnergy, FrozenBondStoresTheWorkOfItsElasticLoading) {
  Drive d;
  d.params.freeze_plasticity = true;
  d.history.state = State::bonded;
  d.to(2e-6, 0.0, 0.0, 2000);  // F_n 22 N, below s_c A_b = 64 N
  const Constants c = constants(d.params);
  const double delta = 2e-6;
  EXPECT_NEAR(d.stored(), c.k_c * delta * delta * delta / 3.0 + 0.5 * c.k_b * delta * delta,
              1e-12 * d.stored());
  EXPECT_LT(std::abs(d.imbalance()), 1e-5);
  EXPECT_EQ(d.plastic, 0.0);
  const double peak = d.stored();
  d.to(-1e-6, 0.0, 0.0, 2000);  // into tension, F_n −2.5 N above −s_t A_b = −3.2 N
  EXPECT_LT(std::abs(d.imbalance()), 1e-5);
  d.to(0.0, 0.0, 0.0, 1000);
  EXPECT_TRUE(d.failures.empty());
  EXPECT_LT(std::abs(d.work), 1e-5 * peak);  // the closed elastic loop returns all
}

// Eq (3) on an unbonded contact: loading stores k_c δ³/3 and dissipates F̄ Δu_n,p; after the
// unloading the stored energy is gone and the work done is the plastic dissipation, the area of
// the hysteresis loop.
TEST(LiFjaerEnergy, Eq3PlasticDissipationClosesTheUnbondedLoadUnloadLoop) {
  Drive d;
  d.to(8e-6, 0.0, 0.0, 2000);
  EXPECT_GT(d.plastic, 0.0);
  EXPECT_GT(d.stored(), 0.0);
  EXPECT_LT(std::abs(d.imbalance()), 1e-4);
  const double plastic_overlap = d.history.plastic_overlap;
  d.to(plastic_overlap, 0.0, 0.0, 2000);  // unload to zero force
  EXPECT_NEAR(d.stored(), 0.0, 1e-20);
  EXPECT_GT(d.work, 0.0);
  EXPECT_LT(std::abs(d.imbalance()), 1e-4);
  EXPECT_NEAR(d.plastic, d.work, 1e-4 * d.work);
}

// Eq (7) in compression and tension: the bond's plastic increments dissipate on loading of
// either sign (F_n Δu_n,p > 0 in tension too), never on unloading.
TEST(LiFjaerEnergy, Eq7BondPlasticityDissipatesInCompressionAndTension) {
  Drive d;
  d.params.s_t = 1e9;  // no tensile failure in this test,
  d.params.C = 1e9;    // nor the shear criterion's cut-off in tension (C + f_b σ_n ≤ 0)
  d.history.state = State::bonded;
  d.to(2e-6, 0.0, 0.0, 2000);
  const double compression = d.plastic;
  EXPECT_GT(compression, 0.0);
  EXPECT_LT(std::abs(d.imbalance()), 1e-4);
  d.to(1e-6, 0.0, 0.0, 1000);  // unloading: elastic
  EXPECT_EQ(d.plastic, compression);
  EXPECT_LT(std::abs(d.imbalance()), 1e-4);
  d.to(-3e-6, 0.0, 0.0, 2000);  // through zero into tension
  EXPECT_GT(d.plastic, compression);
  EXPECT_LT(d.normal_force, 0.0);
  EXPECT_TRUE(d.failures.empty());
  EXPECT_LT(std::abs(d.imbalance()), 1e-4);
}

// Eq (8a) at a constant overlap (constant k_s): a growing bonded shear force takes (1 − h_p) of
// the increment, so the stored energy is (1 − h_p) of the work and the dissipation h_p of it —
// exactly, the trapezoidal work of a linear path being exact; unloading (8b) is elastic.
TEST(LiFjaerEnergy, Eq8aShearPlasticityTakesTheFractionHpOfTheWork) {
  Drive d;
  d.history.state = State::bonded;
  d.params.p_b = 0.0;          // the normal preload stays elastic: the shear terms alone
  d.to(2e-6, 0.0, 0.0, 4000);  // the trapezoidal work of eq (6) is good to ~1e-8 here
  const double normal_work = d.work;
  d.to(2e-6, 1e-6, 0.0, 500);
  const double shear_work = d.work - normal_work;
  const double h_p = d.params.h_p;
  EXPECT_NEAR(d.plastic, h_p * shear_work, 1e-9 * shear_work);
  EXPECT_LT(std::abs(d.imbalance()), 1e-7);
  const double plastic = d.plastic;
  d.to(2e-6, 0.5e-6, 0.0, 500);  // |F_s| shrinks: eq (8b), elastic
  EXPECT_EQ(d.plastic, plastic);
  EXPECT_TRUE(d.failures.empty());
  EXPECT_LT(std::abs(d.imbalance()), 1e-7);
}

// The bond's bending spring (after eq 8b) is linear and elastic: U = |M|²/(2 k_m) = the work.
TEST(LiFjaerEnergy, BondBendingStoresItsWork) {
  Drive d;
  d.history.state = State::bonded;
  d.to(0.0, 0.0, 1e-3, 300);
  const Constants c = constants(d.params);
  EXPECT_NEAR(d.stored(), 0.5 * c.r_s * c.r_s / 4.0 * c.k_b * 1e-6, 1e-12);
  EXPECT_LT(std::abs(d.imbalance()), 1e-12);
}

// Eqs (5), (13): the Coulomb slip work of an unbonded contact sheared past its limit closes the
// budget with the plastic normal work.
TEST(LiFjaerEnergy, Eq5SlipWorkClosesTheUnbondedShearBudget) {
  Drive d;
  d.to(6e-6, 0.0, 0.0, 1000);
  d.to(6e-6, 20e-6, 0.0, 4000);  // far past the Coulomb limit f_ub F_n
  EXPECT_GT(d.friction, 0.0);
  EXPECT_NEAR(d.shear_force.norm(), d.params.f_ub * d.normal_force, 1e-12 * d.normal_force);
  EXPECT_LT(std::abs(d.imbalance()), 1e-4);
}

// Eq (9): a bond pulled apart past s_t releases its stored energy at the failure step; with the
// pair separated the contact is deleted, so the whole bonded energy k_b δ²/2 is released.
TEST(LiFjaerEnergy, Eq9TensileFailureReleasesTheBondEnergy) {
  Drive d;
  d.history.state = State::bonded;  // bonded at u_n,p = 0: tension means separation
  const Constants c = constants(d.params);
  const double failure_delta = -d.params.s_t * kPi * c.r_s * c.r_s / c.k_b;
  d.to(1.5 * failure_delta, 0.0, 0.0, 3000);
  ASSERT_EQ(d.failures.size(), 1u);
  EXPECT_EQ(d.failures[0], BondFailure::tensile);
  EXPECT_EQ(d.history.state, State::unbonded);  // deleted: a later touch starts afresh
  EXPECT_EQ(d.stored(), 0.0);
  // Released: k_b δ²/2 at the failure step's δ (within a step of the criterion).
  const double at_failure = 0.5 * c.k_b * failure_delta * failure_delta;
  EXPECT_NEAR(d.bond_failure, at_failure, 2e-3 * at_failure);
  // The force drops to zero within the failure step: the trapezoidal work is off by half that
  // step's work, ~1e-3 of the total here.
  EXPECT_LT(std::abs(d.imbalance()), 2e-3);
}

// Eq (9) in shear under compression: at failure the stored energy jumps from the bonded to the
// broken springs at the same displacements (eqs 10, 11, 13, the moment reset); the jump is what
// bond_failure_energy reports, and the budget goes on closing in the broken state.
TEST(LiFjaerEnergy, Eq9ShearFailureReportsTheJumpToTheBrokenState) {
  Drive d;
  d.params.p_b = 0.0;
  d.params.h_p = 0.0;
  d.history.state = State::bonded;
  d.to(2e-6, 0.0, 5e-4, 200);
  History before = d.history;
  d.to(2e-6, 40e-6, 5e-4, 8000);
  ASSERT_EQ(d.failures.size(), 1u);
  EXPECT_EQ(d.failures[0], BondFailure::shear);
  EXPECT_EQ(d.history.state, State::broken);
  EXPECT_NE(d.bond_failure, 0.0);
  EXPECT_LT(std::abs(d.imbalance()), 1e-3);
  // The jump in closed form at the failure step: replay the steps up to it.
  Drive replay;
  replay.params = d.params;
  replay.history = before;
  replay.overlap = 2e-6;
  replay.theta = 5e-4;
  const int steps = 8000;
  const double du_s = 40e-6 / steps;
  for (int i = 0; i < steps; ++i) {
    History bonded = replay.history;
    const ContactResponse r =
        LiFjaerLaw::compute(kinematics(2e-6, 0.0, du_s, 0.0), replay.params, replay.history);
    if (r.failure == BondFailure::none) continue;
    // The same step with a bond that cannot fail: the bonded state the failure started from.
    Params unbreakable = replay.params;
    unbreakable.C = 1e12;
    const ContactResponse elastic =
        LiFjaerLaw::compute(kinematics(2e-6, 0.0, du_s, 0.0), unbreakable, bonded);
    ASSERT_EQ(elastic.failure, BondFailure::none);
    const double expected =
        LiFjaerLaw::elastic_energy(kinematics(2e-6), replay.params, bonded) -
        LiFjaerLaw::elastic_energy(kinematics(2e-6), replay.params, replay.history);
    EXPECT_NEAR(r.bond_failure_energy, expected, 1e-12 * std::abs(expected));
    break;
  }
}
