#pragma once
// Linear spring + Coulomb friction contact law (specimen genesis, verification lattices).
//
//   F_n   = k_n u_n + γ_n v_n            (u_n > 0; v_n approach velocity; F_n may dip below 0
//                                          at the end of a damped impact, as for any dashpot)
//   ΔF_s  = −k_s Δu_s                    (incremental; stored shear force rotated objectively
//                                          by the engine)
//   |F_s| ≤ μ max(F_n, 0)                (Coulomb; excess is slip, its work reported)
//   γ_n   = 2 ζ sqrt(k_n m*),  ζ = −ln e / sqrt(π² + ln² e)
//
// so that a head-on impact has coefficient of restitution e (linear spring–dashpot,
// e = exp(−π ζ / sqrt(1 − ζ²)); docs/theory.md §7.4 (b)). e = 1: no damping. No moment.
// Units: SI (N/m, N, m). Sign conventions: dem/contact/contact_law.hpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <span>

#include "dem/contact/contact_law.hpp"
#include "dem/laws/parameter_table.hpp"

namespace grainwave::dem {

struct LinearLaw {
  struct Params {
    double normal_stiffness = 1e6;    // k_n (N/m)
    double shear_stiffness = 0.0;     // k_s (N/m)
    double friction_coefficient = 0;  // μ
    double restitution = 1.0;         // e in (0, 1]; 1 = undamped
  };
  struct History {
    Vec3 shear_force = Vec3::Zero();  // elastic shear force on j (N)
  };
  static constexpr const char* kName = "linear";
  static constexpr const char* kSummary =
      "linear spring and Coulomb friction (the default platens, genesis, lattices)";
  static std::span<const ParameterInfo<Params>> parameters();  // below
  static constexpr bool kUsesMoment = false;

  // ζ from e (docs/theory.md §7.4 (b)); 0 for e >= 1.
  static double damping_ratio(double restitution) {
    if (restitution >= 1.0) return 0.0;
    const double l = std::log(restitution);
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  }

  // The stiffnesses (k_n, k_s) a contact has the moment it forms (optional hook). The engine
  // counts them for bodies near a wall but not touching it when it sizes the time step and the
  // scaled masses, which it does only every few steps: a body that touches a stiff linear plate
  // in between would otherwise meet a spring its mass and step were not sized for. Laws whose
  // stiffness starts at zero (Hertz-type) need no hook.
  static std::pair<double, double> onset_stiffness(const Params& p) {
    return {p.normal_stiffness, p.shear_stiffness};
  }

  // Constants derived once per step by the engine (optional `prepare` hook).
  struct Prepared {
    Params params;
    double zeta;
  };
  static Prepared prepare(const Params& p) { return {p, damping_ratio(p.restitution)}; }

  static ContactResponse compute(const ContactKinematics& kin, const Params& p, History& h) {
    return compute(kin, prepare(p), h);
  }

  static ContactResponse compute(const ContactKinematics& kin, const Prepared& prep, History& h) {
    const Params& p = prep.params;
    ContactResponse r;
    if (kin.overlap <= 0.0) {
      r.delete_contact = true;
      return r;
    }
    const double gamma_n =
        prep.zeta > 0.0 ? 2.0 * prep.zeta * std::sqrt(p.normal_stiffness * kin.effective_mass)
                        : 0.0;
    const double fn = p.normal_stiffness * kin.overlap + gamma_n * kin.normal_velocity;
    // Elastic trial shear force, then Coulomb.
    Vec3 fs = h.shear_force - p.shear_stiffness * kin.shear_increment;
    const double limit = p.friction_coefficient * std::max(fn, 0.0);
    const double fs_norm = fs.norm();
    if (fs_norm > limit) {
      const double scale = fs_norm > 0.0 ? limit / fs_norm : 0.0;
      if (p.shear_stiffness > 0.0)
        r.friction_dissipation = (fs_norm - limit) * limit / p.shear_stiffness;
      fs *= scale;
    }
    h.shear_force = fs;
    r.normal_force = fn;
    r.force_on_j = fn * kin.normal + fs;
    r.normal_stiffness = p.normal_stiffness;
    r.shear_stiffness = p.shear_stiffness;
    r.normal_damping = gamma_n;
    r.viscous_dissipation = gamma_n * kin.normal_velocity * kin.normal_velocity * kin.dt;
    return r;
  }

  static bool persists(const History&) { return false; }

  static double elastic_energy(const ContactKinematics& kin, const Params& p, const History& h) {
    if (kin.overlap <= 0.0) return 0.0;
    double e = 0.5 * p.normal_stiffness * kin.overlap * kin.overlap;
    if (p.shear_stiffness > 0.0) e += 0.5 * h.shear_force.squaredNorm() / p.shear_stiffness;
    return e;
  }
};

// The keys a case file's `law:` / `wall_law:` section takes, and what `grainwave params` prints.
inline std::span<const ParameterInfo<LinearLaw::Params>> LinearLaw::parameters() {
  using P = Params;
  static const ParameterInfo<P> table[] = {
      real_parameter("normal_stiffness", "N/m", &P::normal_stiffness, "normal spring stiffness k_n",
                     0.0, kMaxContactStiffness, true),
      real_parameter("shear_stiffness", "N/m", &P::shear_stiffness,
                     "shear spring stiffness k_s (0: frictionless contacts carry no shear)", 0.0,
                     kMaxContactStiffness),
      real_parameter("friction_coefficient", "-", &P::friction_coefficient,
                     "Coulomb friction coefficient mu", 0.0,
                     std::numeric_limits<double>::infinity()),
      real_parameter("restitution", "-", &P::restitution,
                     "coefficient of restitution e of a head-on impact (1: undamped)", 0.0, 1.0,
                     true),
  };
  return table;
}

}  // namespace grainwave::dem
