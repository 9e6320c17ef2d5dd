#pragma once
// The Li & Fjær (2012) contact law for weak sandstones: unbonded, bonded and broken contacts.
//
// L. Li & E. Fjær, J. Geophys. Res. 117, B05206 (2012), eqs (1)-(13), as reconstructed in
// docs/theory.md §1 (every [I] choice below is a switch in Params). Units SI; compression positive:
// u_n > 0 is overlap, F_n > 0 compression; δ = u_n − u_n,p is the elastic overlap.
//
// Geometry of a contact: r_s = min(r_1, r_2), A_b = π r_s² (bond area),
//   k_c       = a_k       G_s π r_s² / ((r_1 + r_2)(1 − ν_s))    (after eq 2)   [N/m²]
//   k_cbroken = a_kbroken G_s π r_s² / ((r_1 + r_2)(1 − ν_s))    (eq 10)        [N/m²]
//   k_b       = E_b π r_s² / (r_1 + r_2)                          (bond spring)  [N/m]
// A wall (r_2 = +∞) counts as a grain of the particle's own radius (r_2 := r_1) [I].
//
// Unbonded (closed crack, cohesionless contact):
//   (1)  F_n = k_c δ²  (δ > 0), 0 otherwise
//   (3)  Δu_n,p = f_p(F_n) Δu_n  for Δu_n > 0,  f_p = p_b + (p_a − p_b)/(p_c F_n + 1)
//   (4)  ΔF_s = −(k_c δ / b_ub) Δu_s  (δ > 0), 0 otherwise
//   (5)  |F_s| ≤ f_ub F_n  (Coulomb slip, direction kept)
// Bonded (cemented contact):
//   (6)  F_n = k_c δ² + k_b δ  (δ > 0),  k_b δ  (δ ≤ 0, the cement alone in tension)
//   (7)  Δu_n,p = p_b Δu_n  if |F_n| increases (tension or compression), 0 otherwise
//   (8a) ΔF_s = −(1 − h_p)(k_c δ⁺ + k_b)/b_b Δu_s  if |F_s| grows
//   (8b) ΔF_s = −(k_c δ⁺ + k_b)/b_b Δu_s          if |F_s| shrinks       (δ⁺ = max(δ, 0))
//        ΔM  = −(r_s²/4) k_b Δθ_b   (= −k̄_b Ī Δθ_b, k̄_b = E_b/(r_1 + r_2), Ī = π r_s⁴/4)
//   (9)  fails when σ_n ≤ −s_t (tensile), σ_n ≥ s_c (compressive), τ ≥ C + f_b σ_n (shear),
//        σ_n = F_n / A_b, τ = |F_s| / A_b (averages; the moment does not enter)
// Broken (closed crack with some rotational resistance):
//   (10) F_n = k_cbroken δ²  (δ > 0), 0 otherwise; u_n,p keeps evolving with eq (3)
//   (11) ΔF_s = −(k_cbroken δ / b_broken) Δu_s  (δ > 0), 0 otherwise
//   (12) ΔM = −h_w (r_s²/4) k_cbroken δ Δθ_b  (u_n ≥ u_n,p), M = 0 otherwise
//   (13) |F_s| ≤ f_broken F_n
// Transitions: bond() makes any contact bonded with u_n,p := u_n (zero force, genesis §1.5);
// eq (9) makes a bonded contact broken; an unbonded or broken pair that separates (u_n < 0) is
// deleted (delete_contact), and a later touch starts a fresh unbonded contact (History{}).
//
// Incremental update of one step, in this order (the tests integrate the same equations):
//   1. normal: the plastic increment is taken with the force F_n of the previous step (explicit,
//      first order in the step) and applied to the "loading part" of Δu_n, then F_n from δ;
//   2. shear: stiffness from the new δ, objective F_s rotated by the engine beforehand;
//   3. moment; 4. bond failure on the new F_n and F_s; on failure the broken-state forces.
// The returned tangent stiffnesses are the elastic (unloading) ones of docs/theory.md §7.1: they
// set the critical time step; on plastic loading the normal tangent is lower, (1 − f_p) k_n.
//
// Energy (for the engine's budget). Stored: what the elastic unloading branches at the current
// plastic overlap give back, U = U_n + |F_s|²/(2 k_s) + |M|²/(2 k_m) with k_s, k_m the current
// shear and bending stiffnesses and
//   U_n = k δ⁺³/3                          unbonded, broken (eqs 1, 10; k = k_c, k_cbroken)
//   U_n = k_c δ⁺³/3 + k_b δ²/2             bonded (eq 6; δ of either sign)
// Dissipated per step: the force on the plastic displacements, F̄_n Δu_n,p (eqs 3, 7; F̄ the mean
// of the step's old and new force) plus −F̄_s · h_p Δu_s while a bonded |F_s| grows (eq 8a: the
// reduced part of the increment is plastic slip); the Coulomb slip work of eqs 5, 13; and at a
// bond failure (eq 9) the jump of U from the bonded to the broken state at the same displacements
// (bond_failure_energy; it can be negative: a kept F_s on the softer broken shear spring of
// eq 11 stores more). Where k_s or k_m change with δ (eqs 4, 8, 11, 12) the incremental laws are
// not exactly conservative, so a budget closes only up to that.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <utility>

#include "dem/contact/contact_law.hpp"
#include "dem/contact/lanes.hpp"
#include "dem/laws/parameter_table.hpp"

namespace grainwave::dem {

// ---- [I] switches of docs/theory.md §1; the first value of each is the default ------------

// Eq (3), the numerator of the plastic fraction lost in the extraction.
//   difference: f_p = p_b + (p_a − p_b)/(p_c F_n + 1)   (p_a at first touch → p_b under load)
//   product:    f_p = p_b + p_a p_b/(p_c F_n + 1)       (the literal print: 0.57 → 0.3)
enum class PlasticFractionReading : std::uint8_t { difference, product };

// Eq (3) while a gap closes (u_n < u_n,p, no force yet).
//   loaded_only: only the part of Δu_n with δ > 0 is plastic (plasticity accrues under load)
//   literal:     every Δu_n > 0 is plastic, even with the gap open
enum class GapPlasticity : std::uint8_t { loaded_only, literal };

// Eq (7), when the bonded contact deforms plastically.
//   magnitude_increasing: |F_n| grows, judged with the elastic trial force of the step; in a
//                         step that crosses F_n = 0 only the part beyond zero counts
//   literal:              "ΔF_n Δu_n > 0", i.e. every non-zero increment (no hysteresis)
enum class BondedPlasticityCondition : std::uint8_t { magnitude_increasing, literal };

// The bending moment at the instant a bond fails (F_n is recomputed from eq 10 and F_s is kept
// but capped by eq 13 in both cases).
//   reset: M = 0;   keep: M carried into the broken state and evolved by eq (12)
enum class MomentAtFailure : std::uint8_t { reset, keep };

// Bending laws after (8b) and (12).
//   consistent: ΔM = −(r_s²/4) k_b Δθ  and  ΔM = −h_w (r_s²/4) k_cbroken δ Δθ   (N·m)
//   literal:    ΔM = −(π/4) r_s⁴ k_b Δθ and ΔM = −(π/4) h_w r_s⁴ k_cbroken Δθ, numbers in SI
//               (the printed forms, one and two lengths too many)
enum class BendingLaw : std::uint8_t { consistent, literal };

// Eq (16), ε_c,pz = (1/n) Σ u_n,p/(r_1 + r_2) · P: P = |Δz|/Δl as printed (single) or
// (Δz/Δl)² (squared, a contact-strain projection). The diagnostic lives in the engine.
enum class PlasticStrainProjection : std::uint8_t { single, squared };

// Value names of each switch, indexed by the enum value (parameter table, case files).
template <class Choice>
inline constexpr std::array<const char*, 0> kChoiceNames{};
template <>
inline constexpr std::array<const char*, 2> kChoiceNames<PlasticFractionReading>{"difference",
                                                                                 "product"};
template <>
inline constexpr std::array<const char*, 2> kChoiceNames<GapPlasticity>{"loaded_only", "literal"};
template <>
inline constexpr std::array<const char*, 2> kChoiceNames<BondedPlasticityCondition>{
    "magnitude_increasing", "literal"};
template <>
inline constexpr std::array<const char*, 2> kChoiceNames<MomentAtFailure>{"reset", "keep"};
template <>
inline constexpr std::array<const char*, 2> kChoiceNames<BendingLaw>{"consistent", "literal"};
template <>
inline constexpr std::array<const char*, 2> kChoiceNames<PlasticStrainProjection>{"single",
                                                                                  "squared"};

// ---- The parameter table: every parameter declared once -------------------------------------
//
// REAL(name, SI unit, default, tag, meaning), FLAG(name, default, tag, meaning),
// CHOICE(name, enum type, default value, tag, meaning). Tags: P = stated in the paper (Table 1),
// I = inferred in docs/theory.md (§0, §1, §2). This list generates the members of
// LiFjaerLaw::Params and the table LiFjaerLaw::parameters() behind `grainwave params li-fjaer`.
#define GRAINWAVE_LI_FJAER_PARAMETERS(REAL, FLAG, CHOICE)                                         \
  REAL(a_k, "1/m", 1.5e5, "I",                                                                    \
       "grain-contact stiffness constant, eq (1): k_c = a_k G_s pi r_s^2/((r_1+r_2)(1-nu_s)); "   \
       "a_k r_mean = 75 for r_mean = 0.5 mm (docs/theory.md 2.4)")                                \
  REAL(a_kbroken, "1/m", 1.5e5, "I",                                                              \
       "closed-crack stiffness constant, eq (10): k_cbroken like k_c; default a_k, range 0.3-1 "  \
       "a_k")                                                                                     \
  REAL(G_s, "Pa", 41e9, "P", "shear modulus of the grain material")                               \
  REAL(nu_s, "-", 0.1, "P", "Poisson ratio of the grain material")                                \
  REAL(E_b, "Pa", 4e9, "P", "Young's modulus of the cement: k_b = E_b pi r_s^2/(r_1+r_2)")        \
  REAL(b_ub, "-", 5.0, "P", "unbonded shear stiffness divisor, eq (4): k_s = k_c delta/b_ub")     \
  REAL(b_b, "-", 2.0, "P", "bonded shear stiffness divisor, eq (8): k_s = (k_c delta+k_b)/b_b")   \
  REAL(b_broken, "-", 8.0, "P", "broken shear stiffness divisor, eq (11)")                        \
  REAL(p_a, "-", 0.9, "P", "plastic fraction at first touch, eq (3)")                             \
  REAL(p_b, "-", 0.3, "P",                                                                        \
       "asymptotic plastic fraction, eq (3); constant plastic fraction of bonds, eq (7)")         \
  REAL(p_c, "1/N", 0.15, "P",                                                                     \
       "force scale of the plastic fraction, eq (3): transition at 1/p_c (unit inferred)")        \
  REAL(h_p, "-", 0.1, "P", "plastic fraction of a growing bonded shear increment, eq (8a)")       \
  REAL(h_w, "-", 0.1, "P", "bending reduction factor of a broken contact, eq (12)")               \
  REAL(f_ub, "-", 0.3, "P", "friction coefficient of unbonded contacts, eq (5)")                  \
  REAL(f_broken, "-", 0.1, "P", "friction coefficient of broken contacts, eq (13)")               \
  REAL(s_t, "Pa", 5e6, "I", "bond tensile strength, eq (9): fails at sigma_n <= -s_t")            \
  REAL(s_c, "Pa", 200e6, "I",                                                                     \
       "bond compressive strength, eq (9): fails at sigma_n >= s_c; calibrated (docs/theory.md "  \
       "5.2)")                                                                                    \
  REAL(C, "Pa", 9e6, "I",                                                                         \
       "bond cohesion, eq (9): fails at tau >= C + f_b sigma_n; calibrated (docs/theory.md 5.2)") \
  REAL(f_b, "-", 1.0, "I", "bond friction coefficient, eq (9); calibrated (docs/theory.md 5.2)")  \
  CHOICE(plastic_fraction_reading, PlasticFractionReading, difference, "I",                       \
         "eq (3) numerator: (p_a - p_b) or the literal p_a p_b")                                  \
  CHOICE(gap_plasticity, GapPlasticity, loaded_only, "I",                                         \
         "eq (3) while a gap closes: plastic only where delta > 0, or on every approach")         \
  CHOICE(bonded_plasticity_condition, BondedPlasticityCondition, magnitude_increasing, "I",       \
         "eq (7): plastic when |F_n| grows (elastic trial force), or the literal dF_n du_n > 0")  \
  CHOICE(moment_at_failure, MomentAtFailure, reset, "I",                                          \
         "bending moment when a bond fails (F_n from eq 10, F_s capped by eq 13 in both cases)")  \
  CHOICE(bending_law, BendingLaw, consistent, "I",                                                \
         "bending laws after eq (8b) and eq (12): dimensionally consistent, or as printed")       \
  CHOICE(plastic_strain_projection, PlasticStrainProjection, single, "I",                         \
         "eq (16) diagnostic eps_c,pz: |dz|/dl as printed, or (dz/dl)^2")                         \
  FLAG(freeze_plasticity, false, "I",                                                             \
       "no u_n,p increments (eqs 3, 7) and no h_p reduction (eq 8a): elastic wave probes")

struct LiFjaerLaw {
  struct Params {
#define GRAINWAVE_DECLARE_REAL(name, unit, value, tag, doc) double name = value;
#define GRAINWAVE_DECLARE_FLAG(name, value, tag, doc) bool name = value;
#define GRAINWAVE_DECLARE_CHOICE(name, type, value, tag, doc) type name = type::value;
    GRAINWAVE_LI_FJAER_PARAMETERS(GRAINWAVE_DECLARE_REAL, GRAINWAVE_DECLARE_FLAG,
                                  GRAINWAVE_DECLARE_CHOICE)
#undef GRAINWAVE_DECLARE_REAL
#undef GRAINWAVE_DECLARE_FLAG
#undef GRAINWAVE_DECLARE_CHOICE
  };

  enum class State : std::uint8_t { unbonded = 0, bonded = 1, broken = 2 };

  // Default-constructed = a fresh unbonded contact.
  struct History {
    Vec3 shear_force = Vec3::Zero();  // F_s on j, in the contact plane
    Vec3 moment = Vec3::Zero();       // bending moment M on j
    double plastic_overlap = 0.0;     // u_n,p
    double normal_force = 0.0;        // F_n of the last step (eq 3's f_p, eq 7's test)
    State state = State::unbonded;
    // Explicit, zeroed padding: the engine stores and hashes histories by their bytes
    // (snapshots, state_hash), so no byte may be indeterminate.
    std::array<std::uint8_t, 7> padding{};
  };
  static_assert(sizeof(History) == 2 * sizeof(Vec3) + 3 * sizeof(double),
                "History must have no implicit padding");

  static constexpr const char* kName = "li-fjaer";
  static constexpr const char* kSummary =
      "Li & Fjaer (2012) contact law: unbonded, bonded and broken contacts (docs/theory.md 1)";

  // The constants of a run, derived from Params once (the engine's optional `prepare` hook), so
  // that a contact costs one division. Stiffness and strength factors multiply r_s² or
  // r_s²/(r_1 + r_2) of the contact.
  struct Prepared {
    double grain_stiffness;  // a_k G_s π/(1 − ν_s):        k_c = this · r_s²/(r_1 + r_2)
    double crack_stiffness;  // a_kbroken G_s π/(1 − ν_s):  k_cbroken likewise
    double bond_stiffness;   // E_b π:                      k_b likewise
    double inv_b_ub, inv_b_b, inv_b_broken;
    double p_b, p_c, fraction_numerator;  // eq (3): f_p = p_b + numerator/(p_c F_n + 1)
    double shear_growth_factor;           // 1 − h_p (eq 8a), 1 with plasticity frozen
    double h_w, f_ub, f_broken, f_b;
    double tensile_strength, compressive_strength, cohesion;  // π s_t, π s_c, π C (× r_s²)
    bool freeze_plasticity, literal_gap_plasticity, literal_bonded_condition, keep_moment,
        literal_bending;
  };
  static Prepared prepare(const Params& p);
  // Controls::freeze_plasticity: as if Params::freeze_plasticity were set, for the steps of a
  // probe (the Model and its hash stay as they are).
  static void freeze_plasticity(Prepared& p) {
    p.freeze_plasticity = true;
    p.shear_growth_factor = 1.0;
  }

  static ContactResponse compute(const ContactKinematics& k, const Params& p, History& h) {
    return compute(k, prepare(p), h);
  }
  static ContactResponse compute(const ContactKinematics& k, const Prepared& p, History& h);

  // Bonds keep the contact while the gap is open; unbonded and broken pairs are deleted.
  static bool persists(const History& h) {
    return h.state == State::bonded;
  }

  // Bonding step of specimen genesis (docs/theory.md §1.5): the contact becomes bonded with
  // u_n,p := u_n, so that every force is zero at this moment (also for a small gap, u_n < 0).
  // Which pairs are bonded (gap tolerance) is the engine's choice
  // (Simulation::bond_touching_pairs).
  static void bond(History& h, const ContactKinematics& k) {
    h = History{};
    h.state = State::bonded;
    h.plastic_overlap = k.overlap;
  }

  // Stored elastic energy (J) of the contact after compute(): the energy budget's hook (the
  // engine calls the Prepared form, so an energy step costs no prepare() per contact).
  static double elastic_energy(const ContactKinematics& k, const Params& p, const History& h) {
    return elastic_energy(k, prepare(p), h);
  }
  static double elastic_energy(const ContactKinematics& k, const Prepared& p, const History& h);

  // The parameter table (every parameter of Params once, in declaration order).
  static std::span<const ParameterInfo<Params>> parameters();
};

// ---- Implementation (inline: the per-contact hot loop) ---------------------------------------

inline LiFjaerLaw::Prepared LiFjaerLaw::prepare(const Params& p) {
  const double pi = std::numbers::pi;
  const double grain = p.G_s * pi / (1.0 - p.nu_s);
  return {p.a_k * grain,
          p.a_kbroken * grain,
          p.E_b * pi,
          1.0 / p.b_ub,
          1.0 / p.b_b,
          1.0 / p.b_broken,
          p.p_b,
          p.p_c,
          p.plastic_fraction_reading == PlasticFractionReading::difference ? p.p_a - p.p_b
                                                                           : p.p_a * p.p_b,
          p.freeze_plasticity ? 1.0 : 1.0 - p.h_p,
          p.h_w,
          p.f_ub,
          p.f_broken,
          p.f_b,
          pi * p.s_t,
          pi * p.s_c,
          pi * p.C,
          p.freeze_plasticity,
          p.gap_plasticity == GapPlasticity::literal,
          p.bonded_plasticity_condition == BondedPlasticityCondition::literal,
          p.moment_at_failure == MomentAtFailure::keep,
          p.bending_law == BendingLaw::literal};
}

namespace lanes::scalar {
#include "dem/laws/li_fjaer_lanes.hpp"
}  // namespace lanes::scalar

namespace li_fjaer_detail {

using lanes::scalar::lanes_of;
using lanes::scalar::vec3_of;
inline lanes::scalar::LiFjaerSlot slot_of(const LiFjaerLaw::History& h) {
  return {lanes_of(h.shear_force),
          lanes_of(h.moment),
          h.plastic_overlap,
          h.normal_force,
          h.state == LiFjaerLaw::State::bonded,
          h.state == LiFjaerLaw::State::broken};
}
// r_s² and r_s²/(r_1 + r_2), the factors of A_b, k_c, k_cbroken and k_b; a wall (r_2 = +∞)
// counts as a grain of the particle's own radius.
inline std::pair<double, double> contact_areas(const ContactKinematics& k) {
  const double r_small = std::min(k.radius_i, k.radius_j);
  const double r_sum = std::isfinite(k.radius_j) ? k.radius_i + k.radius_j : 2.0 * k.radius_i;
  const double r_small2 = r_small * r_small;
  return {r_small2, r_small2 / r_sum};
}
inline double stored_energy(double overlap, double r_small2, double area_per_length,
                            const LiFjaerLaw::Prepared& p, const LiFjaerLaw::History& h) {
  return lanes::scalar::li_fjaer_stored_energy(p, overlap, r_small2, area_per_length, slot_of(h));
}

// Eq (9) made a bonded contact broken this step (state, F_s and M after the bonded step): broken
// at once, F_n from eq (10), F_s kept but capped by eq (13), M per the switch and eq (12) (zero
// while the crack is open). Returns F_n.
inline double break_bond(const ContactKinematics& k, const LiFjaerLaw::Prepared& p,
                         LiFjaerLaw::History& h, const lanes::scalar::LiFjaerResult& step,
                         double r_small2, double area_per_length, ContactResponse& out) {
  const double bonded_energy = stored_energy(k.overlap, r_small2, area_per_length, p, h);
  const double bond_area = std::numbers::pi * r_small2;
  out.failure_normal_stress = h.normal_force / bond_area;
  out.failure_shear_stress = std::sqrt(h.shear_force.squaredNorm()) / bond_area;
  h.state = LiFjaerLaw::State::broken;
  const double k_cbroken = p.crack_stiffness * area_per_length;
  const double delta_plus = step.delta_plus;
  const double normal_force = k_cbroken * delta_plus * delta_plus;
  lanes::scalar::V3 shear = lanes_of(h.shear_force);
  lanes::scalar::li_fjaer_coulomb_slip(true, shear, p.f_broken * normal_force, 0.0);
  h.shear_force = vec3_of(shear);
  if (!p.keep_moment || step.delta < 0.0) h.moment.setZero();
  out.normal_stiffness = 2.0 * k_cbroken * delta_plus;
  out.shear_stiffness = k_cbroken * delta_plus * p.inv_b_broken;
  out.bending_stiffness = lanes::scalar::li_fjaer_crack_bending(p, r_small2, k_cbroken, delta_plus);
  if (k.overlap < 0.0) {
    // The crack opened past contact in the same step: the contact goes, the crack stays.
    h = LiFjaerLaw::History{};
    out.delete_contact = true;
    out.bond_failure_energy = bonded_energy;
    return 0.0;
  }
  h.normal_force = normal_force;
  out.bond_failure_energy =
      bonded_energy - stored_energy(k.overlap, r_small2, area_per_length, p, h);
  return normal_force;
}

}  // namespace li_fjaer_detail

// The step over lanes (dem/laws/li_fjaer_lanes.hpp) on one contact, then a failing bond's
// transition to the broken state.
inline ContactResponse LiFjaerLaw::compute(const ContactKinematics& k, const Prepared& p,
                                           History& h) {
  using namespace li_fjaer_detail;
  ContactResponse out;

  // An unbonded or broken pair that has separated keeps no history.
  if (h.state != State::bonded && k.overlap < 0.0) {
    h = History{};
    out.delete_contact = true;
    return out;
  }
  const auto [r_small2, area_per_length] = contact_areas(k);
  const lanes::scalar::LiFjaerContact contact{k.overlap,
                                              k.overlap_increment,
                                              r_small2,
                                              area_per_length,
                                              lanes_of(k.normal),
                                              lanes_of(k.shear_increment),
                                              lanes_of(k.bend_increment)};
  lanes::scalar::LiFjaerSlot slot = slot_of(h);
  const lanes::scalar::LiFjaerResult step = lanes::scalar::li_fjaer(p, true, contact, slot);
  h.shear_force = vec3_of(slot.shear_force);
  h.moment = vec3_of(slot.moment);
  h.plastic_overlap = slot.plastic_overlap;
  h.normal_force = slot.normal_force;
  out.normal_stiffness = step.kn;
  out.shear_stiffness = step.ks;
  out.bending_stiffness = step.kbend;
  out.plastic_dissipation = step.plastic_work;
  out.friction_dissipation = step.friction_work;
  double normal_force = slot.normal_force;
  if (step.tensile | step.compressive | step.shear) [[unlikely]] {
    out.failure = step.tensile       ? BondFailure::tensile
                  : step.compressive ? BondFailure::compressive
                                     : BondFailure::shear;
    normal_force = break_bond(k, p, h, step, r_small2, area_per_length, out);
    if (out.delete_contact) return out;
  }
  out.normal_force = normal_force;
  out.force_on_j = normal_force * k.normal + h.shear_force;
  out.moment_on_j = h.moment;
  return out;
}

inline double LiFjaerLaw::elastic_energy(const ContactKinematics& k, const Prepared& p,
                                         const History& h) {
  const auto [r_small2, area_per_length] = li_fjaer_detail::contact_areas(k);
  return li_fjaer_detail::stored_energy(k.overlap, r_small2, area_per_length, p, h);
}

}  // namespace grainwave::dem
