#pragma once
// Hertz–Mindlin contact law with Mindlin no-slip tangential stiffness, Coulomb friction and
// optional viscous damping from a restitution coefficient (Tsuji et al. 1992 form, as in
// LIGGGHTS `model hertz` / `tangential history`). Both bodies are of one material (E, ν), walls
// too; a wall is passed with radius_j = +∞ (R* = r_i).
//
//   E* = E / (2 (1 − ν²)),   G* = E / (4 (2 − ν)(1 + ν)),   R* = r_i r_j / (r_i + r_j)
//   a  = sqrt(R* u_n)                                          (contact radius)
//   F_n = (4/3) E* sqrt(R*) u_n^{3/2} + γ_n v_n                (v_n approach velocity)
//   k_n = dF_n/du_n = 2 E* a ,   k_t = 8 G* a                  (Mindlin no-slip, tangent)
//   ΔF_s^el = −k_t Δu_s ;   F_s = F_s^el − γ_t v_t ;   |F_s| ≤ μ max(F_n, 0)
//   γ_{n,t} = −2 sqrt(5/6) β sqrt(k_{n,t} m*),   β = ln e / sqrt(ln² e + π²)
//
// On slip the total shear force is scaled to the Coulomb limit and the stored elastic part is set
// to the scaled total plus the dashpot part (LIGGGHTS convention), so sliding does not let the
// spring wind up. e >= 1 disables damping. No moment (no rolling resistance).
// Units: SI. Sign conventions: dem/contact/contact_law.hpp.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <span>

#include "dem/contact/contact_law.hpp"
#include "dem/contact/lanes.hpp"
#include "dem/laws/parameter_table.hpp"

namespace grainwave::dem {

struct HertzMindlinLaw {
  struct Params {
    double youngs_modulus = 10e9;     // E (Pa), particles and walls
    double poisson_ratio = 0.2;       // ν
    double friction_coefficient = 0;  // μ
    double restitution = 1.0;         // e in (0, 1]; 1 = undamped
  };
  struct History {
    Vec3 shear_force = Vec3::Zero();  // elastic shear force on j (N)
  };
  static constexpr const char* kName = "hertz-mindlin";
  static constexpr const char* kSummary =
      "Hertz-Mindlin contacts with Coulomb friction (the default platens' alternative, genesis "
      "and the peer comparisons)";
  static std::span<const ParameterInfo<Params>> parameters();  // dem/laws/hertz_mindlin_law.cpp
  static constexpr bool kUsesMoment = false;

  static double effective_modulus(const Params& p) {
    return p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  }
  static double effective_shear_modulus(const Params& p) {
    return p.youngs_modulus / (4.0 * (2.0 - p.poisson_ratio) * (1.0 + p.poisson_ratio));
  }
  static double effective_radius(double ri, double rj) {
    return std::isinf(rj) ? ri : ri * rj / (ri + rj);
  }
  // −2 sqrt(5/6) β, the factor in front of sqrt(k m*).
  static double damping_factor(double restitution) {
    if (restitution >= 1.0) return 0.0;
    const double l = std::log(restitution);
    const double beta = l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
    return -2.0 * std::sqrt(5.0 / 6.0) * beta;
  }

  // Constants of a run, derived once per step by the engine (optional `prepare` hook), so the
  // per-contact work has no log or division by material constants.
  struct Prepared {
    double e_star, g_star, damping, friction;
    double shear_damping_ratio;  // γ_t / γ_n = sqrt(k_t / k_n) = sqrt(4 G* / E*)
  };
  static Prepared prepare(const Params& p) {
    const double e = effective_modulus(p), g = effective_shear_modulus(p);
    return {e, g, damping_factor(p.restitution), p.friction_coefficient, std::sqrt(4.0 * g / e)};
  }

  static ContactResponse compute(const ContactKinematics& kin, const Params& p, History& h) {
    return compute(kin, prepare(p), h);
  }

  // The law's equations over lanes (dem/laws/hertz_mindlin_lanes.hpp), on one contact.
  static ContactResponse compute(const ContactKinematics& kin, const Prepared& p, History& h);

  static bool persists(const History&) { return false; }

  // (8/15) E* sqrt(R*) u^{5/2} + |F_s|² / (2 k_t)
  static double elastic_energy(const ContactKinematics& kin, const Prepared& p, const History& h);
  static double elastic_energy(const ContactKinematics& kin, const Params& p, const History& h) {
    return elastic_energy(kin, prepare(p), h);
  }
};

namespace lanes::scalar {
#include "dem/laws/hertz_mindlin_lanes.hpp"
}  // namespace lanes::scalar

inline ContactResponse HertzMindlinLaw::compute(const ContactKinematics& kin, const Prepared& p,
                                                History& h) {
  using namespace lanes::scalar;
  ContactResponse r;
  if (kin.overlap <= 0.0) {
    r.delete_contact = true;
    return r;
  }
  const HertzMindlinContact c{effective_radius(kin.radius_i, kin.radius_j),
                              kin.overlap,
                              kin.normal_velocity,
                              lanes_of(kin.normal),
                              lanes_of(kin.shear_velocity),
                              lanes_of(kin.shear_increment),
                              lanes_of(h.shear_force)};
  const HertzMindlinResult out =
      hertz_mindlin<true>(p, true, c, kin.dt, [&] { return kin.effective_mass; });
  h.shear_force = vec3_of(out.shear_force);
  r.normal_force = out.normal_force;
  r.force_on_j = vec3_of(out.force);
  r.normal_stiffness = out.kn;
  r.shear_stiffness = out.kt;
  r.normal_damping = out.gamma_n;
  r.friction_dissipation = out.friction_work;
  r.viscous_dissipation = out.viscous_work;
  return r;
}

inline double HertzMindlinLaw::elastic_energy(const ContactKinematics& kin, const Prepared& p,
                                              const History& h) {
  if (kin.overlap <= 0.0) return 0.0;
  const double a = std::sqrt(effective_radius(kin.radius_i, kin.radius_j) * kin.overlap);
  return lanes::scalar::hertz_mindlin_energy(p, a, 8.0 * p.g_star * a, kin.overlap,
                                             lanes::scalar::lanes_of(h.shear_force));
}

}  // namespace grainwave::dem
