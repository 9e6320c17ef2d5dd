// The Li–Fjær law (docs/theory.md §1, eqs 1-13) driven through prescribed u_n(t), u_s(t), θ(t)
// histories and compared step by step with a direct scalar integration of the same equations
// written here; plus bonding, deletion, the [I] switches, freeze_plasticity, the tangent
// stiffnesses of §7.1 and objectivity under rigid-body motion (docs/theory.md §7.4 (c)).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "dem/laws/li_fjaer_law.hpp"
#include "tests/dem/li_fjaer_test_contact.hpp"

namespace {

using grainwave::dem::BendingLaw;
using grainwave::dem::BondedPlasticityCondition;
using grainwave::dem::ContactKinematics;
using grainwave::dem::ContactResponse;
using grainwave::dem::GapPlasticity;
using grainwave::dem::LiFjaerLaw;
using grainwave::dem::PlasticFractionReading;
using grainwave::dem::Vec3;
using Params = LiFjaerLaw::Params;
using History = LiFjaerLaw::History;
using State = LiFjaerLaw::State;

using namespace grainwave::dem::li_fjaer_testing;

// A prescribed history: samples of u_n, u_s, θ, each leg linear between waypoints.
struct Path {
  std::vector<double> u_n, u_s, theta;
};
Path make_path(const std::vector<std::array<double, 3>>& waypoints, int steps_per_leg) {
  Path path;
  for (std::size_t w = 0; w + 1 < waypoints.size(); ++w) {
    for (int s = (w == 0 ? 0 : 1); s <= steps_per_leg; ++s) {
      const double f = static_cast<double>(s) / steps_per_leg;
      path.u_n.push_back((1 - f) * waypoints[w][0] + f * waypoints[w + 1][0]);
      path.u_s.push_back((1 - f) * waypoints[w][1] + f * waypoints[w + 1][1]);
      path.theta.push_back((1 - f) * waypoints[w][2] + f * waypoints[w + 1][2]);
    }
  }
  return path;
}

// The direct scalar integration: F_n, F_s (along t), M (about b), u_n,p.
struct Reference {
  double u_np = 0.0, normal = 0.0, shear = 0.0, moment = 0.0;
};

double plastic_fraction(double force, const Params& p) {  // eq (3), (p_a − p_b) reading
  return p.p_b + (p.p_a - p.p_b) / (p.p_c * force + 1.0);
}

// Eqs (1), (3), (4), (5) — unbonded; eqs (10), (3), (11), (12), (13) — broken.
void reference_grain_step(Reference& r, double u_n, double du_n, double du_s, double dtheta,
                          const Params& p, bool broken) {
  const Constants c = constants(p);
  const double k = broken ? c.k_cbroken : c.k_c;
  // Eq (3), plastic only on the part of the approach with u_n > u_n,p.
  if (du_n > 0.0) {
    const double loaded = std::min(du_n, u_n - r.u_np);
    if (loaded > 0.0) r.u_np += plastic_fraction(r.normal, p) * loaded;
  }
  const double delta = u_n - r.u_np;
  r.normal = delta > 0.0 ? k * delta * delta : 0.0;
  if (delta > 0.0) r.shear -= k * delta / (broken ? p.b_broken : p.b_ub) * du_s;
  const double limit = (broken ? p.f_broken : p.f_ub) * r.normal;
  if (std::abs(r.shear) > limit) r.shear = std::copysign(limit, r.shear);
  if (broken && delta >= 0.0) {
    r.moment -= p.h_w * c.r_s * c.r_s / 4.0 * k * delta * dtheta;
  } else {
    r.moment = 0.0;
  }
}

// Eqs (6), (7) (|F_n| increasing, elastic trial force), (8a), (8b) and the bond moment.
void reference_bond_step(Reference& r, double u_n, double du_n, double du_s, double dtheta,
                         const Params& p) {
  const Constants c = constants(p);
  auto force = [&](double d) { return d > 0.0 ? c.k_c * d * d + c.k_b * d : c.k_b * d; };
  const double trial = force(u_n - r.u_np);
  if (r.normal * trial < 0.0) {
    r.u_np += p.p_b * (u_n - r.u_np);  // crossed zero: plastic beyond zero only
  } else if (std::abs(trial) > std::abs(r.normal)) {
    r.u_np += p.p_b * du_n;
  }
  const double delta = u_n - r.u_np;
  r.normal = force(delta);
  const double ds = -(c.k_c * std::max(delta, 0.0) + c.k_b) / p.b_b * du_s;
  r.shear += std::abs(r.shear + ds) > std::abs(r.shear) ? (1.0 - p.h_p) * ds : ds;
  r.moment -= c.r_s * c.r_s / 4.0 * c.k_b * dtheta;
}

// Which regimes a path visited (so that a test is sure it exercised them).
struct Coverage {
  int open = 0;         // F_n = 0 with the pair still overlapping (u_n < u_n,p)
  int slip = 0;         // |F_s| at the Coulomb limit
  int tension = 0;      // F_n < 0 (bonded)
  int plastic = 0;      // u_n,p changed
  int elastic = 0;      // u_n,p unchanged with Δu_n ≠ 0
  int shear_grows = 0;  // |F_s| grew (eq 8a for bonds)
  int shear_shrinks = 0;
};

// Runs the law and the reference along `path` and compares F_n, F_s, M, u_n,p at every step.
Coverage expect_path_matches(const Path& path, const Params& p, History h, Reference r) {
  const State state = h.state;
  double peak = 1e-30, peak_shear = 1e-30, peak_moment = 1e-30;
  std::vector<Reference> got, want;
  Coverage seen;
  for (std::size_t s = 1; s < path.u_n.size(); ++s) {
    const double du_n = path.u_n[s] - path.u_n[s - 1];
    const double du_s = path.u_s[s] - path.u_s[s - 1];
    const double dth = path.theta[s] - path.theta[s - 1];
    const Reference before = r;
    const ContactResponse out = LiFjaerLaw::compute(kinematics(path.u_n[s], du_n, du_s, dth), p, h);
    EXPECT_EQ(h.state, state) << "step " << s;
    EXPECT_FALSE(out.delete_contact) << "step " << s;
    if (state == State::bonded) {
      reference_bond_step(r, path.u_n[s], du_n, du_s, dth, p);
    } else {
      reference_grain_step(r, path.u_n[s], du_n, du_s, dth, p, state == State::broken);
    }
    // The response carries the history's forces, resolved in the contact frame.
    EXPECT_NEAR(out.force_on_j.dot(kNormal), out.normal_force,
                1e-12 * (1 + std::abs(out.normal_force)));
    EXPECT_EQ(out.moment_on_j, h.moment);
    got.push_back({h.plastic_overlap, out.normal_force, h.shear_force.dot(kShearAxis),
                   h.moment.dot(kBendAxis)});
    want.push_back(r);
    peak = std::max(peak, std::abs(r.normal));
    peak_shear = std::max(peak_shear, std::abs(r.shear));
    peak_moment = std::max(peak_moment, std::abs(r.moment));

    const double limit = (state == State::broken ? p.f_broken : p.f_ub) * r.normal;
    seen.open += r.normal == 0.0 && path.u_n[s] < r.u_np;
    seen.slip +=
        state != State::bonded && r.normal > 0.0 && std::abs(r.shear) >= limit * (1 - 1e-12);
    seen.tension += r.normal < 0.0;
    seen.plastic += r.u_np != before.u_np;
    seen.elastic += r.u_np == before.u_np && du_n != 0.0;
    seen.shear_grows += std::abs(r.shear) > std::abs(before.shear);
    seen.shear_shrinks += std::abs(r.shear) < std::abs(before.shear);
  }
  for (std::size_t s = 0; s < got.size(); ++s) {
    EXPECT_NEAR(got[s].u_np, want[s].u_np, 1e-12 * std::abs(want[s].u_np) + 1e-20) << "step " << s;
    EXPECT_NEAR(got[s].normal, want[s].normal, 1e-10 * peak) << "step " << s;
    EXPECT_NEAR(got[s].shear, want[s].shear, 1e-10 * peak_shear) << "step " << s;
    EXPECT_NEAR(got[s].moment, want[s].moment, 1e-10 * peak_moment) << "step " << s;
    if (::testing::Test::HasFailure()) break;  // one step's report is enough
  }
  return seen;
}

// Strengths so high that no bond fails (paths of the bonded state).
Params unbreakable() {
  Params p;
  p.s_t = p.s_c = p.C = 1e15;
  return p;
}

}  // namespace

// Eqs (1), (3), (4), (5): load, unload until the elastic overlap is gone, reload past the previous
// maximum, unload again; shear back and forth through stick and Coulomb slip.
TEST(LiFjaerUnbonded, LoadUnloadReloadMatchesDirectIntegrationOfEqs1To5) {
  const Path path = make_path({{0.0, 0.0, 0.0},
                               {5e-6, 1e-6, 1e-3},
                               {3e-6, -1e-6, -1e-3},
                               {7e-6, 2e-6, 0.0},
                               {6e-6, 0.0, 2e-3},
                               {8e-6, -2e-6, 0.0}},
                              300);
  const Coverage seen = expect_path_matches(path, Params{}, History{}, Reference{});
  EXPECT_GT(seen.open, 0);
  EXPECT_GT(seen.slip, 0);
  EXPECT_GT(seen.plastic, 0);
  EXPECT_GT(seen.elastic, 0);
  EXPECT_GT(seen.shear_grows, 0);
  EXPECT_GT(seen.shear_shrinks, 0);
}

// Eqs (6), (7), (8a), (8b) and the bond moment: bonded at an overlap, compression, unloading
// into tension, more tension, back into compression; shear and bending reversals.
TEST(LiFjaerBonded, CompressionTensionCyclesMatchDirectIntegrationOfEqs6To8) {
  const double u0 = 2e-6;  // overlap at bonding
  const Path path = make_path({{u0, 0.0, 0.0},
                               {u0 + 3e-6, 1e-6, 1e-3},
                               {u0 - 1e-6, -1e-6, -2e-3},
                               {u0 - 2e-6, 0.5e-6, 0.0},
                               {u0 + 4e-6, 2e-6, 1e-3},
                               {u0 + 1e-6, -1e-6, 0.0}},
                              250);
  History h;
  LiFjaerLaw::bond(h, kinematics(u0, 0.0, 0.0, 0.0));
  Reference r;
  r.u_np = u0;
  const Coverage seen = expect_path_matches(path, unbreakable(), h, r);
  EXPECT_GT(seen.tension, 0);
  EXPECT_GT(seen.plastic, 0);
  EXPECT_GT(seen.elastic, 0);
  EXPECT_GT(seen.shear_grows, 0);
  EXPECT_GT(seen.shear_shrinks, 0);
}

// Eq (7) with a constant fraction: on monotonic loading from bonding δ = (1 − p_b)(u_n − u_0)
// exactly, and unloading keeps u_n,p (closed form, no reference integration).
TEST(LiFjaerBonded, Eq7ConstantPlasticFractionOnLoadingElasticOnUnloading) {
  const Params p = unbreakable();
  const double u0 = 1e-6;
  History h;
  LiFjaerLaw::bond(h, kinematics(u0, 0.0, 0.0, 0.0));
  double u = u0;
  for (int s = 0; s < 100; ++s) {
    u += 3e-8;
    LiFjaerLaw::compute(kinematics(u, 3e-8, 0.0, 0.0), p, h);
    EXPECT_NEAR(u - h.plastic_overlap, (1.0 - p.p_b) * (u - u0), 1e-18);
  }
  const double u_np = h.plastic_overlap;
  for (int s = 0; s < 50; ++s) {
    u -= 3e-8;
    LiFjaerLaw::compute(kinematics(u, -3e-8, 0.0, 0.0), p, h);
    EXPECT_EQ(h.plastic_overlap, u_np);
  }
  // Tension: |F_n| grows again, plastic extension u_n,p decreases by p_b |Δu_n|.
  const Constants c = constants(p);
  LiFjaerLaw::compute(kinematics(u_np, u_np - u, 0.0, 0.0), p, h);  // δ = 0: elastic
  EXPECT_EQ(h.plastic_overlap, u_np);
  u = u_np;
  for (int s = 0; s < 20; ++s) {
    u -= 1e-8;
    const double before = h.plastic_overlap;
    const ContactResponse out = LiFjaerLaw::compute(kinematics(u, -1e-8, 0.0, 0.0), p, h);
    EXPECT_NEAR(h.plastic_overlap - before, -p.p_b * 1e-8, 1e-20);
    EXPECT_NEAR(out.normal_force, c.k_b * (u - h.plastic_overlap), 1e-12);
    EXPECT_LT(out.normal_force, 0.0);
  }
}

// Eqs (10), (3), (11), (12), (13): a broken contact loaded, unloaded to an open crack (u_n,p > u_n,
// M = 0), reloaded; shear through slip at f_broken F_n, bending with h_w.
TEST(LiFjaerBroken, LoadUnloadReloadMatchesDirectIntegrationOfEqs10To13) {
  const Path path = make_path({{1e-6, 0.0, 0.0},
                               {4e-6, 1e-6, 2e-3},
                               {2.5e-6, -1e-6, -1e-3},
                               {6e-6, 2e-6, 1e-3},
                               {5e-6, 0.0, -2e-3}},
                              300);
  History h;
  h.state = State::broken;
  h.plastic_overlap = 1e-6;
  Reference r;
  r.u_np = 1e-6;
  const Coverage seen = expect_path_matches(path, Params{}, h, r);
  EXPECT_GT(seen.open, 0);
  EXPECT_GT(seen.slip, 0);
  EXPECT_GT(seen.plastic, 0);
  EXPECT_GT(seen.elastic, 0);
}

// Bonding step (§1.5): u_n,p := u_n, every force zero right after bonding, also across a small gap.
TEST(LiFjaerBonding, ZeroForceRightAfterBonding) {
  const Params p;
  for (const double u0 : {3e-6, 0.0, -1e-10}) {
    History h;
    h.shear_force = Vec3(1.0, 2.0, 3.0);  // whatever the contact carried before
    h.moment = Vec3(1e-3, 0.0, 0.0);
    h.plastic_overlap = 1e-6;
    h.normal_force = 5.0;
    LiFjaerLaw::bond(h, kinematics(u0, 0.0, 0.0, 0.0));
    EXPECT_EQ(h.state, State::bonded);
    EXPECT_EQ(h.plastic_overlap, u0);
    const ContactResponse out = LiFjaerLaw::compute(kinematics(u0, 0.0, 0.0, 0.0), p, h);
    EXPECT_EQ(out.normal_force, 0.0);
    EXPECT_EQ(out.force_on_j, Vec3::Zero());
    EXPECT_EQ(out.moment_on_j, Vec3::Zero());
    EXPECT_EQ(out.failure, grainwave::dem::BondFailure::none);
    EXPECT_TRUE(LiFjaerLaw::persists(h));
  }
}

// State transitions (§1.4): an unbonded or broken pair that separates is deleted; a bond persists
// in tension; a fresh History is a new unbonded contact.
TEST(LiFjaerTransitions, SeparatedUnbondedAndBrokenContactsAreDeletedBondsPersist) {
  const Params p = unbreakable();
  for (const State state : {State::unbonded, State::broken}) {
    History h;
    h.state = state;
    LiFjaerLaw::compute(kinematics(4e-6, 4e-6, 0.0, 0.0), p, h);
    EXPECT_FALSE(LiFjaerLaw::persists(h));
    const ContactResponse out = LiFjaerLaw::compute(kinematics(-1e-9, -4e-6, 0.0, 0.0), p, h);
    EXPECT_TRUE(out.delete_contact);
    EXPECT_EQ(out.force_on_j, Vec3::Zero());
    EXPECT_EQ(h.state, State::unbonded);
    EXPECT_EQ(h.plastic_overlap, 0.0);
  }
  History bonded;
  LiFjaerLaw::bond(bonded, kinematics(0.0, 0.0, 0.0, 0.0));
  const ContactResponse out = LiFjaerLaw::compute(kinematics(-1e-7, -1e-7, 0.0, 0.0), p, bonded);
  EXPECT_FALSE(out.delete_contact);
  EXPECT_LT(out.normal_force, 0.0);
  EXPECT_TRUE(LiFjaerLaw::persists(bonded));
  EXPECT_EQ(History{}.state, State::unbonded);
}

// Eq (3) switch: with the literal numerator p_a p_b, f_p runs from p_a p_b + p_b = 0.57 at first
// touch (instead of p_a = 0.9).
TEST(LiFjaerSwitches, Eq3LiteralProductReading) {
  Params p;
  p.plastic_fraction_reading = PlasticFractionReading::product;
  History h;
  LiFjaerLaw::compute(kinematics(1e-7, 1e-7, 0.0, 0.0), p, h);
  EXPECT_NEAR(h.plastic_overlap, (p.p_a * p.p_b + p.p_b) * 1e-7, 1e-22);
  History d;
  LiFjaerLaw::compute(kinematics(1e-7, 1e-7, 0.0, 0.0), Params{}, d);
  EXPECT_NEAR(d.plastic_overlap, p.p_a * 1e-7, 1e-22);
}

// Eq (3) while a gap closes: by default only the part of Δu_n at δ > 0 is plastic; the literal
// rule also makes the closing of the gap plastic.
TEST(LiFjaerSwitches, Eq3PlasticityWhileAGapCloses) {
  for (const GapPlasticity rule : {GapPlasticity::loaded_only, GapPlasticity::literal}) {
    Params p;
    p.gap_plasticity = rule;
    History h;
    h.plastic_overlap = 5e-6;                                     // open gap of 5e-6 − u_n
    LiFjaerLaw::compute(kinematics(4e-6, 1e-6, 0.0, 0.0), p, h);  // still in the gap
    const double expected_gap = rule == GapPlasticity::literal ? 5e-6 + p.p_a * 1e-6 : 5e-6;
    EXPECT_NEAR(h.plastic_overlap, expected_gap, 1e-20);
    // A step that closes the gap and loads: default plastic only beyond u_n,p.
    const double u_np = h.plastic_overlap;
    LiFjaerLaw::compute(kinematics(u_np + 2e-7, 1e-6, 0.0, 0.0), p, h);
    const double loaded = rule == GapPlasticity::literal ? 1e-6 : 2e-7;
    EXPECT_NEAR(h.plastic_overlap, u_np + p.p_a * loaded, 1e-20);
  }
}

// Eq (7) literal condition ΔF_n Δu_n > 0: unloading is plastic too (no elastic unloading).
TEST(LiFjaerSwitches, Eq7LiteralConditionMakesUnloadingPlastic) {
  Params p = unbreakable();
  p.bonded_plasticity_condition = BondedPlasticityCondition::literal;
  History h;
  LiFjaerLaw::bond(h, kinematics(0.0, 0.0, 0.0, 0.0));
  LiFjaerLaw::compute(kinematics(2e-6, 2e-6, 0.0, 0.0), p, h);
  EXPECT_NEAR(h.plastic_overlap, p.p_b * 2e-6, 1e-20);
  LiFjaerLaw::compute(kinematics(1e-6, -1e-6, 0.0, 0.0), p, h);
  EXPECT_NEAR(h.plastic_overlap, p.p_b * 1e-6, 1e-20);
}

// Bending laws after eq (8b) and of eq (12): the printed forms (π/4) r_s⁴ k_b and
// (π/4) h_w r_s⁴ k_cbroken, against the consistent (r_s²/4) k_b and h_w (r_s²/4) k_cbroken δ.
TEST(LiFjaerSwitches, BendingLawsConsistentAndLiteral) {
  for (const BendingLaw law : {BendingLaw::consistent, BendingLaw::literal}) {
    Params p = unbreakable();
    p.bending_law = law;
    const Constants c = constants(p);
    const double r4 = std::pow(c.r_s, 4);
    History bond;
    LiFjaerLaw::bond(bond, kinematics(0.0, 0.0, 0.0, 0.0));
    ContactResponse out = LiFjaerLaw::compute(kinematics(0.0, 0.0, 0.0, 1e-4), p, bond);
    const double k_bond =
        law == BendingLaw::consistent ? c.r_s * c.r_s / 4 * c.k_b : kPi / 4 * r4 * c.k_b;
    EXPECT_NEAR(out.bending_stiffness, k_bond, 1e-12 * k_bond);
    EXPECT_NEAR(out.moment_on_j.dot(kBendAxis), -k_bond * 1e-4, 1e-12 * k_bond * 1e-4);

    History crack;
    crack.state = State::broken;
    const double delta = 1e-6;
    out = LiFjaerLaw::compute(kinematics(delta, 0.0, 0.0, 1e-4), p, crack);
    const double k_crack = law == BendingLaw::consistent
                               ? p.h_w * c.r_s * c.r_s / 4 * c.k_cbroken * delta
                               : kPi / 4 * p.h_w * r4 * c.k_cbroken;
    EXPECT_NEAR(out.bending_stiffness, k_crack, 1e-12 * k_crack);
    EXPECT_NEAR(out.moment_on_j.dot(kBendAxis), -k_crack * 1e-4, 1e-12 * k_crack * 1e-4);
  }
}

// freeze_plasticity (eqs 3, 7, 8a off): normal and shear cycles are closed elastic loops, u_n,p
// does not ratchet; with plasticity on the same cycles ratchet u_n,p and shift F_s.
TEST(LiFjaerFreezePlasticity, ClosedElasticLoopsNoRatchetOfPlasticOverlap) {
  for (const State state : {State::unbonded, State::bonded, State::broken}) {
    for (const bool freeze : {true, false}) {
      Params p = unbreakable();
      History h;
      const double u0 = 8e-6;
      if (state == State::bonded) {
        LiFjaerLaw::bond(h, kinematics(2e-6, 0.0, 0.0, 0.0));
      } else {
        h.state = state;
        h.plastic_overlap = 2e-6;
      }
      // Preload with plasticity on (the operating point of a wave probe), then cycle.
      LiFjaerLaw::compute(kinematics(u0, u0 - 2e-6, 0.0, 0.0), p, h);
      p.freeze_plasticity = freeze;
      const double u_np0 = h.plastic_overlap;
      const double force0 = h.normal_force;
      const int steps = 200;
      const double amplitude = 2e-7, shear_amplitude = 5e-8;
      double u = u0, u_s = 0.0, work = 0.0, force = force0;
      std::vector<double> u_np_after_cycle, shear_after_cycle;
      for (int cycle = 0; cycle < 5; ++cycle) {
        // A normal cycle, then a shear cycle at the operating overlap.
        for (int s = 1; s <= 2 * steps; ++s) {
          const double phase = 2 * kPi * s / steps;
          const double u_new = s <= steps ? u0 + amplitude * std::sin(phase) : u0;
          const double u_s_new = s <= steps ? 0.0 : shear_amplitude * std::sin(phase);
          const ContactResponse out =
              LiFjaerLaw::compute(kinematics(u_new, u_new - u, u_s_new - u_s, 0.0), p, h);
          work += 0.5 * (force + out.normal_force) * (u_new - u);
          force = out.normal_force;
          u = u_new;
          u_s = u_s_new;
        }
        u_np_after_cycle.push_back(h.plastic_overlap);
        shear_after_cycle.push_back(h.shear_force.dot(kShearAxis));
      }
      if (freeze) {
        for (std::size_t c = 0; c < u_np_after_cycle.size(); ++c) {
          EXPECT_EQ(u_np_after_cycle[c], u_np0) << "state " << int(state);
        }
        EXPECT_NEAR(h.normal_force, force0, 1e-12 * force0);
        EXPECT_NEAR(work, 0.0, 1e-12 * force0 * amplitude);  // no hysteresis
        for (const double shear : shear_after_cycle) {
          EXPECT_NEAR(shear, 0.0, 1e-12 * force0) << "state " << int(state);
        }
      } else {
        EXPECT_GT(u_np_after_cycle.back(), u_np_after_cycle.front()) << "state " << int(state);
        EXPECT_GT(u_np_after_cycle.front(), u_np0);
        EXPECT_GT(work, 0.0);  // dissipated
      }
    }
  }
}

// Physics.md §7.1: the returned tangent stiffnesses equal finite differences of the law (elastic,
// i.e. with plasticity frozen) for every state, in compression and (bonded) in tension.
TEST(LiFjaerStiffness, TangentStiffnessesOfSection7_1MatchFiniteDifferences) {
  Params p = unbreakable();
  p.freeze_plasticity = true;
  struct Case {
    State state;
    double delta;
  };
  for (const Case& c : {Case{State::unbonded, 1.3e-6}, Case{State::bonded, 1.3e-6},
                        Case{State::bonded, -0.4e-6}, Case{State::broken, 1.3e-6}}) {
    const double u_np = 3e-6, u = u_np + c.delta;
    History base;
    base.state = c.state;
    base.plastic_overlap = u_np;
    const ContactResponse at = LiFjaerLaw::compute(kinematics(u, 0.0, 0.0, 0.0), p, base);
    const double h = 1e-11;
    auto normal_at = [&](double du) {
      History copy = base;
      return LiFjaerLaw::compute(kinematics(u + du, du, 0.0, 0.0), p, copy).normal_force;
    };
    auto shear_at = [&](double du_s) {
      History copy = base;
      LiFjaerLaw::compute(kinematics(u, 0.0, du_s, 0.0), p, copy);
      return copy.shear_force.dot(kShearAxis);
    };
    auto moment_at = [&](double dth) {
      History copy = base;
      LiFjaerLaw::compute(kinematics(u, 0.0, 0.0, dth), p, copy);
      return copy.moment.dot(kBendAxis);
    };
    const double k_n = (normal_at(h) - normal_at(-h)) / (2 * h);
    const double k_s = -(shear_at(h) - shear_at(-h)) / (2 * h);
    const double k_r = -(moment_at(1e-9) - moment_at(-1e-9)) / 2e-9;
    EXPECT_NEAR(at.normal_stiffness, k_n, 1e-6 * k_n) << "state " << int(c.state);
    EXPECT_NEAR(at.shear_stiffness, k_s, 1e-6 * k_s) << "state " << int(c.state);
    EXPECT_NEAR(at.bending_stiffness, k_r, 1e-6 * std::abs(k_r) + 1e-30)
        << "state " << int(c.state);

    // The closed forms of the §7.1 table.
    const Constants k = constants(p);
    const double dp = std::max(c.delta, 0.0);
    switch (c.state) {
      case State::unbonded:
        EXPECT_NEAR(at.normal_stiffness, 2 * std::sqrt(k.k_c * at.normal_force), 1e-9 * k_n);
        EXPECT_NEAR(at.shear_stiffness, k.k_c * dp / p.b_ub, 1e-9 * k_s);
        EXPECT_EQ(at.bending_stiffness, 0.0);
        break;
      case State::bonded:
        if (c.delta > 0) {
          EXPECT_NEAR(at.normal_stiffness, std::sqrt(k.k_b * k.k_b + 4 * k.k_c * at.normal_force),
                      1e-9 * k_n);
        } else {
          EXPECT_NEAR(at.normal_stiffness, k.k_b, 1e-9 * k_n);
        }
        EXPECT_NEAR(at.shear_stiffness, (k.k_c * dp + k.k_b) / p.b_b, 1e-9 * k_s);
        EXPECT_NEAR(at.bending_stiffness, k.k_b * k.r_s * k.r_s / 4, 1e-9 * k_r);
        break;
      case State::broken:
        EXPECT_NEAR(at.normal_stiffness, 2 * k.k_cbroken * dp, 1e-9 * k_n);
        EXPECT_NEAR(at.shear_stiffness, k.k_cbroken * dp / p.b_broken, 1e-9 * k_s);
        break;
    }
  }
}

// Objectivity (§7.4 (c)): a bonded, loaded pair moved as a rigid body — translation plus a quarter
// turn in small steps — keeps F_n, |F_s|, |M| and u_n,p; the forces turn with the pair. The test
// plays the engine: kinematics from particle motion with the contact point in the middle of the
// overlap, and the objective rotation of the stored F_s and M by the step's rotation.
TEST(LiFjaerObjectivity, RigidBodyTranslationAndRotationOfABondedPairChangesNoForce) {
  const Params p = unbreakable();
  const double ri = kRadiusI, rj = kRadiusJ, u0 = 2e-6;
  Vec3 xi(0.01, -0.02, 0.03);
  Vec3 xj = xi + (ri + rj - u0) * kNormal;
  History h;
  LiFjaerLaw::bond(h, kinematics(u0, 0.0, 0.0, 0.0));
  // Load the bond: compression, shear and bending (the frame of kinematics() is the pair's).
  ContactResponse out = LiFjaerLaw::compute(kinematics(u0 + 1e-6, 1e-6, 4e-7, 2e-4), p, h);
  const double u = u0 + 1e-6;
  xj = xi + (ri + rj - u) * kNormal;
  const Vec3 force0 = out.force_on_j, moment0 = h.moment;
  const double normal0 = out.normal_force, u_np0 = h.plastic_overlap;
  ASSERT_GT(h.shear_force.norm(), 0.0);
  ASSERT_GT(h.moment.norm(), 0.0);

  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  const Vec3 velocity(0.2, 0.1, -0.3);
  const double dt = 1e-6, omega = (kPi / 2) / (1000 * dt);  // a quarter turn in 1000 steps
  const Eigen::Matrix3d step_rotation = Eigen::AngleAxisd(omega * dt, axis).toRotationMatrix();
  Eigen::Matrix3d total = Eigen::Matrix3d::Identity();
  for (int s = 0; s < 1000; ++s) {
    // Rigid motion about the pair's centre c: x → c + V dt + R (x − c).
    const Vec3 centre = 0.5 * (xi + xj);
    const Vec3 xi_new = centre + velocity * dt + step_rotation * (xi - centre);
    const Vec3 xj_new = centre + velocity * dt + step_rotation * (xj - centre);
    const Vec3 spin = omega * axis;
    // Kinematics as the engine computes them, at the end of the step.
    const Vec3 d = xj_new - xi_new;
    const Vec3 n = d.normalized();
    const double overlap = ri + rj - d.norm();
    const Vec3 contact = xi_new + (ri - 0.5 * overlap) * n;
    const Vec3 centre_new = 0.5 * (xi_new + xj_new);
    auto point_velocity = [&](const Vec3& x, const Vec3& at) {
      return Vec3(velocity + spin.cross(x - centre_new) + spin.cross(at - x));
    };
    const Vec3 v_rel = point_velocity(xj_new, contact) - point_velocity(xi_new, contact);
    ContactKinematics k = kinematics(overlap, overlap - (ri + rj - (xj - xi).norm()), 0.0, 0.0);
    k.normal = n;
    k.shear_increment = (v_rel - v_rel.dot(n) * n) * dt;
    k.bend_increment = Vec3::Zero();  // ω_j − ω_i = 0
    // Objective rotation of the stored history (the engine's job), then the law.
    h.shear_force = step_rotation * h.shear_force;
    h.moment = step_rotation * h.moment;
    out = LiFjaerLaw::compute(k, p, h);
    total = step_rotation * total;
    xi = xi_new;
    xj = xj_new;
  }
  EXPECT_NEAR(out.normal_force, normal0, 1e-9 * normal0);
  EXPECT_NEAR(h.plastic_overlap, u_np0, 1e-9 * u_np0);
  EXPECT_LT((out.force_on_j - total * force0).norm(), 1e-9 * force0.norm());
  EXPECT_LT((out.moment_on_j - total * moment0).norm(), 1e-9 * moment0.norm());
  EXPECT_EQ(h.state, State::bonded);
}

// Walls (r_j = +∞) count as a grain of the particle's radius in k_c (after eq 2).
TEST(LiFjaerWalls, WallContactUsesTheParticleRadiusTwice) {
  const Params p;
  ContactKinematics k = kinematics(1e-6, 1e-6, 0.0, 0.0);
  k.radius_j = std::numeric_limits<double>::infinity();
  Params frozen = p;
  frozen.freeze_plasticity = true;
  History h;
  const ContactResponse out = LiFjaerLaw::compute(k, frozen, h);
  const Constants c = constants(p, kRadiusI, kRadiusI);
  EXPECT_NEAR(out.normal_force, c.k_c * 1e-12, 1e-12 * c.k_c * 1e-12);
  EXPECT_TRUE(std::isfinite(out.normal_stiffness));
}
