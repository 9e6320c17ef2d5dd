// Bond failure (Li & Fjær 2012 eq 9 and the two criteria before it) exactly at its thresholds,
// each with its label; what the contact carries into the broken state; Coulomb slip limits of
// eqs (5) and (13). docs/theory.md §1.3, §7.4 (c).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dem/laws/li_fjaer_law.hpp"
#include "tests/dem/li_fjaer_test_contact.hpp"

namespace {

namespace lt = grainwave::dem::li_fjaer_testing;
using grainwave::dem::BondFailure;
using grainwave::dem::ContactKinematics;
using grainwave::dem::ContactResponse;
using grainwave::dem::LiFjaerLaw;
using grainwave::dem::MomentAtFailure;
using grainwave::dem::Vec3;
using Params = LiFjaerLaw::Params;
using History = LiFjaerLaw::History;
using State = LiFjaerLaw::State;

constexpr double kRadiusI = 0.5e-3;
constexpr double kRadiusJ = 0.6e-3;
constexpr double kMargin = 1e-9;  // relative distance from a threshold
const Vec3 kNormal = Vec3(0.0, 0.6, 0.8);
const Vec3 kShearAxis = Vec3(1.0, 0.0, 0.0);
const Vec3 kBendAxis = Vec3(0.0, 0.8, -0.6);

// This test's contact (its own radii and frame) through the shared builders of the law tests.
using Constants = lt::Constants;
Constants constants(const Params& p) {
  return lt::constants(p, kRadiusI, kRadiusJ);
}

ContactKinematics kinematics(double overlap, double d_overlap, double d_shear = 0.0,
                             double d_theta = 0.0) {
  return lt::step_kinematics(kNormal, kShearAxis, kBendAxis, kRadiusI, kRadiusJ, overlap, d_overlap,
                             d_shear, d_theta);
}

// The elastic overlap at which the bonded normal force is F (eq 6 inverted).
double bonded_delta(double force, const Constants& c) {
  if (force <= 0.0) return force / c.k_b;
  return (-c.k_b + std::sqrt(c.k_b * c.k_b + 4.0 * c.k_c * force)) / (2.0 * c.k_c);
}

// A bond made at overlap u0 and driven in `steps` steps to the overlap at which its normal force
// is `force`: on monotonic loading from bonding δ = (1 − p_b)(u_n − u0) (eq 7).
struct Bond {
  History history;
  double overlap;
  ContactResponse last;
};
Bond load_bond(double force, const Params& p, double u0 = 5e-6, int steps = 50) {
  Bond b{{}, u0, {}};
  LiFjaerLaw::bond(b.history, kinematics(u0, 0.0));
  const double target = u0 + bonded_delta(force, constants(p)) / (1.0 - p.p_b);
  for (int s = 1; s <= steps; ++s) {
    const double u = u0 + (target - u0) * s / steps;
    b.last = LiFjaerLaw::compute(kinematics(u, u - b.overlap), p, b.history);
    b.overlap = u;
  }
  return b;
}

// Shears a bond at constant overlap until |F_s| = force: a growing shear force takes the
// (1 − h_p) share of eq (8a).
ContactResponse shear_bond(Bond& b, double force, const Params& p, int steps = 50) {
  const Constants c = constants(p);
  const double delta = b.overlap - b.history.plastic_overlap;
  const double k_s = (c.k_c * std::max(delta, 0.0) + c.k_b) / p.b_b;
  const double total = force / ((1.0 - p.h_p) * k_s);
  for (int s = 0; s < steps; ++s) {
    b.last = LiFjaerLaw::compute(kinematics(b.overlap, 0.0, total / steps), p, b.history);
    if (b.last.failure != BondFailure::none) break;
  }
  return b.last;
}

}  // namespace

// Tensile criterion: σ_n = F_n / A_b ≤ −s_t.
TEST(LiFjaerFailure, TensileAtSigmaNEqualsMinusSt) {
  const Params p;
  const double area = constants(p).area;
  const Bond below = load_bond(-p.s_t * area * (1 - kMargin), p);
  EXPECT_EQ(below.last.failure, BondFailure::none);
  EXPECT_EQ(below.history.state, State::bonded);
  EXPECT_NEAR(below.last.normal_force / area, -p.s_t, 2 * kMargin * p.s_t);

  const Bond above = load_bond(-p.s_t * area * (1 + kMargin), p);
  EXPECT_EQ(above.last.failure, BondFailure::tensile);
  EXPECT_EQ(above.history.state, State::broken);
  EXPECT_NEAR(above.last.failure_normal_stress, -p.s_t, 2 * kMargin * p.s_t);
  EXPECT_EQ(above.last.failure_shear_stress, 0.0);
  // The crack is open (δ < 0) but the pair still overlaps: no force, the contact stays.
  EXPECT_EQ(above.last.normal_force, 0.0);
  EXPECT_EQ(above.last.force_on_j, Vec3::Zero());
  EXPECT_FALSE(above.last.delete_contact);
}

// A bond that fails in tension after the pair has separated (u_n < 0) is deleted on that step,
// with the failure still reported.
TEST(LiFjaerFailure, TensileFailureOfASeparatedPairDeletesTheContact) {
  const Params p;
  const Bond b = load_bond(-p.s_t * constants(p).area * (1 + kMargin), p, /*u0=*/1e-7);
  ASSERT_LT(b.overlap, 0.0);
  EXPECT_EQ(b.last.failure, BondFailure::tensile);
  EXPECT_TRUE(b.last.delete_contact);
  EXPECT_EQ(b.history.state, State::unbonded);  // a later touch is a fresh contact
}

// Compressive criterion: σ_n ≥ s_c.
TEST(LiFjaerFailure, CompressiveAtSigmaNEqualsSc) {
  const Params p;
  const Constants c = constants(p);
  const Bond below = load_bond(p.s_c * c.area * (1 - kMargin), p);
  EXPECT_EQ(below.last.failure, BondFailure::none);
  const Bond above = load_bond(p.s_c * c.area * (1 + kMargin), p);
  EXPECT_EQ(above.last.failure, BondFailure::compressive);
  EXPECT_NEAR(above.last.failure_normal_stress, p.s_c, 2 * kMargin * p.s_c);
  // Broken at once: F_n from eq (10) with the same elastic overlap.
  const double delta = above.overlap - above.history.plastic_overlap;
  EXPECT_NEAR(above.last.normal_force, c.k_cbroken * delta * delta, 1e-12 * p.s_c * c.area);
  EXPECT_EQ(above.history.state, State::broken);
}

// Shear criterion (eq 9): τ = |F_s| / A_b ≥ C + f_b σ_n, at several normal stresses including
// tension.
TEST(LiFjaerFailure, ShearAtTauEqualsCPlusFbSigmaN) {
  const Params p;
  const double area = constants(p).area;
  for (const double sigma_n : {-2e6, 0.0, 5e6, 20e6, 60e6}) {
    const double strength = p.C + p.f_b * sigma_n;
    Bond below = load_bond(sigma_n * area, p);
    ASSERT_EQ(below.last.failure, BondFailure::none);
    EXPECT_EQ(shear_bond(below, strength * area * (1 - kMargin), p).failure, BondFailure::none)
        << sigma_n;
    Bond above = load_bond(sigma_n * area, p);
    const ContactResponse out = shear_bond(above, strength * area * (1 + kMargin), p);
    EXPECT_EQ(out.failure, BondFailure::shear) << sigma_n;
    EXPECT_NEAR(out.failure_shear_stress, strength, 4 * kMargin * strength) << sigma_n;
    EXPECT_NEAR(out.failure_normal_stress, sigma_n, 1e-9 * p.C) << sigma_n;
  }
}

// At failure [I default]: F_n from eq (10), F_s kept but capped by eq (13), M reset; with
// moment_at_failure = keep the moment survives into the broken state.
TEST(LiFjaerFailure, ForcesCarriedIntoTheBrokenState) {
  for (const MomentAtFailure rule : {MomentAtFailure::reset, MomentAtFailure::keep}) {
    Params p;
    p.moment_at_failure = rule;
    const Constants c = constants(p);
    const double sigma_n = 10e6;
    Bond b = load_bond(sigma_n * c.area, p);
    b.last = LiFjaerLaw::compute(kinematics(b.overlap, 0.0, 0.0, 1e-3), p, b.history);  // bend
    const Vec3 moment = b.history.moment;
    ASSERT_GT(moment.norm(), 0.0);
    const ContactResponse out = shear_bond(b, 2.0 * (p.C + p.f_b * sigma_n) * c.area, p);
    ASSERT_EQ(out.failure, BondFailure::shear);
    const double delta = b.overlap - b.history.plastic_overlap;
    const double broken_normal = c.k_cbroken * delta * delta;
    EXPECT_NEAR(out.normal_force, broken_normal, 1e-12 * broken_normal);
    // The bonded shear force (≈ strength) exceeds f_broken F_n: capped, direction kept.
    EXPECT_NEAR(b.history.shear_force.norm(), p.f_broken * broken_normal, 1e-12 * broken_normal);
    EXPECT_GT(-b.history.shear_force.dot(kShearAxis), 0.0);
    if (rule == MomentAtFailure::reset) {
      EXPECT_EQ(out.moment_on_j, Vec3::Zero());
    } else {
      EXPECT_EQ(out.moment_on_j, moment);
    }
    // The broken contact then follows eqs (10)-(13): it slips at f_broken F_n.
    const ContactResponse next =
        LiFjaerLaw::compute(kinematics(b.overlap, 0.0, 1e-6), p, b.history);
    EXPECT_EQ(next.failure, BondFailure::none);
    EXPECT_NEAR(b.history.shear_force.norm(), p.f_broken * next.normal_force,
                1e-12 * next.normal_force);
  }
}

// Eq (9) is checked in the order tensile, compressive, shear: a step that meets the tensile and
// the shear criterion at once (C + f_b σ_n < 0 at σ_n = −s_t) is labelled tensile.
TEST(LiFjaerFailure, TensileTakesPrecedenceOverShear) {
  Params p;
  p.C = 1e6;
  const Bond b = load_bond(-p.s_t * constants(p).area * 1.01, p, 5e-6, /*steps=*/1);
  EXPECT_EQ(b.last.failure, BondFailure::tensile);
}

// Eq (5): an unbonded contact slips at f_ub F_n; eq (13): a broken one at f_broken F_n. The shear
// force grows with the secant stiffness of eqs (4)/(11) and then stays exactly at the limit.
TEST(LiFjaerSlip, CoulombLimitsAtFubFnAndFbrokenFn) {
  for (const State state : {State::unbonded, State::broken}) {
    const Params p;
    const Constants c = constants(p);
    const double friction = state == State::unbonded ? p.f_ub : p.f_broken;
    const double k = state == State::unbonded ? c.k_c : c.k_cbroken;
    const double b_s = state == State::unbonded ? p.b_ub : p.b_broken;
    History h;
    h.state = state;
    h.plastic_overlap = 1e-6;
    const double u = 3e-6, delta = 2e-6;
    ContactResponse out = LiFjaerLaw::compute(kinematics(u, 0.0), p, h);
    const double normal = k * delta * delta;
    ASSERT_NEAR(out.normal_force, normal, 1e-12 * normal);
    const double du_s = 2e-8;
    int slipping = 0;
    for (int s = 1; s <= 400; ++s) {
      out = LiFjaerLaw::compute(kinematics(u, 0.0, du_s), p, h);
      const double stick = k * delta / b_s * du_s * s;  // |F_s| without slip
      const double expected = std::min(stick, friction * normal);
      EXPECT_NEAR(h.shear_force.norm(), expected, 1e-12 * normal) << "step " << s;
      EXPECT_LE(h.shear_force.norm(), friction * normal * (1 + 1e-15));
      // Once sliding, each step slips by Δu_s at the limit: the work f F_n Δu_s is dissipated.
      if (stick - k * delta / b_s * du_s > friction * normal) {
        EXPECT_NEAR(out.friction_dissipation, friction * normal * du_s, 1e-9 * normal * du_s);
      }
      if (stick <= friction * normal) {
        EXPECT_EQ(out.friction_dissipation, 0.0);
      }
      slipping += stick > friction * normal;
    }
    EXPECT_GT(slipping, 100);
    // Direction kept: opposing the relative displacement.
    EXPECT_NEAR(h.shear_force.normalized().dot(kShearAxis), -1.0, 1e-15);
    // Reversal: elastic back from the limit.
    out = LiFjaerLaw::compute(kinematics(u, 0.0, -du_s), p, h);
    EXPECT_NEAR(h.shear_force.norm(), friction * normal - k * delta / b_s * du_s, 1e-12 * normal);
  }
}
