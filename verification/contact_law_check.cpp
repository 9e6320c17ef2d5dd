#include "verification/contact_law_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analytic/contact_laws.hpp"
#include "analytic/plastic_overlap.hpp"

namespace grainwave::verification {
namespace {

using Law = dem::LiFjaerLaw;
using State = Law::State;

// The contact constants, computed by the analytic module (independently of the DEM law).
struct Constants {
  double k_c, k_cbroken, k_b, area;
};

Constants constants(const Law::Params& p, double r) {
  return {analytic::power2_contact_coefficient(p.a_k, p.G_s, p.nu_s, r, r),
          analytic::power2_contact_coefficient(p.a_kbroken, p.G_s, p.nu_s, r, r),
          analytic::bond_stiffness(p.E_b, r, r), std::numbers::pi * r * r};
}

dem::ContactKinematics kinematics(double radius, double overlap, double overlap_increment,
                                  double shear_increment) {
  dem::ContactKinematics k{};
  k.normal = dem::Vec3(0, 0, 1);
  k.overlap = overlap;
  k.overlap_increment = overlap_increment;
  k.shear_increment = dem::Vec3(shear_increment, 0, 0);
  k.bend_increment = dem::Vec3::Zero();
  k.normal_velocity = 0.0;
  k.shear_velocity = dem::Vec3::Zero();
  k.radius_i = radius;
  k.radius_j = radius;
  k.effective_mass = 1.0;
  k.dt = 1.0;
  return k;
}

analytic::PlasticOverlapLaw overlap_law(const Law::Params& p, const Constants& c, State s) {
  if (s == State::bonded) return analytic::PlasticOverlapLaw::bonded(c.k_c, c.k_b, p.p_b);
  return analytic::PlasticOverlapLaw::unbonded(s == State::broken ? c.k_cbroken : c.k_c, p.p_a,
                                               p.p_b, p.p_c);
}

// The exact normal response, segment by segment, with the law's own state machine.
class NormalReference {
 public:
  NormalReference(const Law::Params& p, const Constants& c, State s, double u_np)
      : p_(p), c_(c), state_(s), u_np_(u_np) {}

  // Samples of one monotonic segment from u_from to each of `targets`.
  std::vector<std::pair<double, double>> segment(double u_from, const std::vector<double>& targets,
                                                 std::vector<int>& states) {
    std::vector<std::pair<double, double>> out;  // (F_n, u_n,p)
    double u_prev = u_from;
    for (double u : targets) {
      step(u_prev, u);
      out.emplace_back(force(u), u_np_);
      states.push_back(static_cast<int>(state_));
      u_prev = u;
    }
    return out;
  }

 private:
  double force(double u) const {
    const double d = u - u_np_;
    if (state_ == State::bonded) return d > 0 ? (c_.k_c * d + c_.k_b) * d : c_.k_b * d;
    const double k = state_ == State::broken ? c_.k_cbroken : c_.k_c;
    return d > 0 ? k * d * d : 0.0;
  }

  // Exact update from u0 to u1 (the DEM's discrete failure rule: checked at the end of the step).
  void step(double u0, double u1) {
    if (state_ != State::bonded && u1 < 0.0) {  // separated: the contact is deleted
      state_ = State::unbonded;
      u_np_ = 0.0;
      return;
    }
    if (p_.freeze_plasticity) {
      // elastic: u_n,p unchanged
    } else if (u1 > u0) {
      const analytic::PlasticOverlapPath path(overlap_law(p_, c_, state_), u0, u_np_);
      u_np_ = path.at(u1).plastic_overlap;
    } else if (state_ == State::bonded) {
      // Unloading a bond: elastic while in compression, plastic (p_b) once in tension (|F_n|
      // grows again), eq (7).
      const double d0 = u0 - u_np_;
      const double u_zero = u0 - std::max(d0, 0.0);  // where δ reaches 0
      if (u1 < u_zero) u_np_ += p_.p_b * (u1 - u_zero);
    }
    if (state_ == State::bonded) {
      const double f = force(u1);
      const double tau_limit = p_.C * c_.area + p_.f_b * f;
      if (f <= -p_.s_t * c_.area || f >= p_.s_c * c_.area || tau_limit <= 0.0) {
        state_ = State::broken;
        if (u1 < 0.0) {
          state_ = State::unbonded;
          u_np_ = 0.0;
        }
      }
    }
  }

  const Law::Params& p_;
  Constants c_;
  State state_;
  double u_np_;
};

void finish(ContactLoop& loop) {
  double scale = 0.0, err = 0.0;
  for (const auto& s : loop.samples) scale = std::max(scale, std::abs(s.reference_force));
  for (const auto& s : loop.samples) {
    err = std::max(err, std::abs(s.force - s.reference_force));
    if (s.state != s.reference_state) loop.state_mismatches++;
  }
  loop.force_scale = scale;
  loop.max_relative_force_error = scale > 0 ? err / scale : err;
}

std::vector<double> segment_points(double from, double to, int steps) {
  std::vector<double> v(static_cast<std::size_t>(steps));
  for (int i = 1; i <= steps; ++i) v[i - 1] = from + (to - from) * i / steps;
  return v;
}

}  // namespace

ContactLoop run_normal_loop(const std::string& name, const Law::Params& params, State initial,
                            double radius, const std::vector<double>& turning_points,
                            int steps_per_segment) {
  if (turning_points.size() < 2 || steps_per_segment < 1) {
    throw std::invalid_argument("run_normal_loop: need two turning points and >= 1 step");
  }
  const Constants c = constants(params, radius);
  Law::History h;
  double u = turning_points.front();
  if (initial == State::bonded) {
    Law::bond(h, kinematics(radius, u, 0.0, 0.0));
  } else if (initial == State::unbonded) {
    if (u != 0.0) throw std::invalid_argument("run_normal_loop: a fresh contact starts at u_n = 0");
  } else {
    throw std::invalid_argument("run_normal_loop: start bonded or unbonded (broken follows)");
  }
  NormalReference reference(params, c, initial, h.plastic_overlap);
  ContactLoop loop{name, {}, 0, 0, 0};
  for (std::size_t s = 1; s < turning_points.size(); ++s) {
    const auto targets = segment_points(u, turning_points[s], steps_per_segment);
    std::vector<int> ref_states;
    const auto ref = reference.segment(u, targets, ref_states);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const double du = targets[i] - u;
      u = targets[i];
      const dem::ContactResponse r = Law::compute(kinematics(radius, u, du, 0.0), params, h);
      if (r.delete_contact) h = Law::History{};
      loop.samples.push_back({u, r.normal_force, ref[i].first, h.plastic_overlap, ref[i].second,
                              static_cast<int>(h.state), ref_states[i]});
    }
  }
  finish(loop);
  return loop;
}

ContactLoop run_shear_loop(const std::string& name, const Law::Params& params, State initial,
                           double radius, double overlap, const std::vector<double>& turning_points,
                           int steps_per_segment) {
  const Constants c = constants(params, radius);
  // Put the contact at elastic overlap `overlap` with no plastic overlap change.
  Law::Params elastic = params;
  elastic.freeze_plasticity = true;
  Law::History h;
  if (initial == State::bonded) Law::bond(h, kinematics(radius, 0.0, 0.0, 0.0));
  dem::ContactResponse r = Law::compute(kinematics(radius, overlap, overlap, 0.0), elastic, h);
  const double fn = r.normal_force;

  // Exact reference at constant δ: secant-type shear stiffness per state, the (1 − h_p) factor
  // while |F_s| grows in a bond, Coulomb caps, shear failure of the bond (eq 9), then eq (13).
  State ref_state = initial;
  const double k_bonded = (c.k_c * overlap + c.k_b) / params.b_b;
  const double fn_broken = c.k_cbroken * overlap * overlap;
  auto ref_fn = [&] { return ref_state == State::broken ? fn_broken : fn; };
  double fs_ref = 0.0;

  ContactLoop loop{name, {}, 0, 0, 0};
  double us = turning_points.front();
  for (std::size_t s = 1; s < turning_points.size(); ++s) {
    for (double target : segment_points(us, turning_points[s], steps_per_segment)) {
      const double dus = target - us;
      us = target;
      r = Law::compute(kinematics(radius, overlap, 0.0, dus), params, h);
      if (ref_state == State::bonded) {
        double inc = -k_bonded * dus;
        if (!params.freeze_plasticity && std::abs(fs_ref + inc) > std::abs(fs_ref)) {
          inc *= 1.0 - params.h_p;
        }
        fs_ref += inc;
        if (std::abs(fs_ref) >= params.C * c.area + params.f_b * fn) {
          ref_state = State::broken;
          const double cap = params.f_broken * fn_broken;
          fs_ref = std::clamp(fs_ref, -cap, cap);
        }
      } else {
        const bool broken = ref_state == State::broken;
        const double kg = broken ? c.k_cbroken : c.k_c;
        fs_ref -= kg * overlap / (broken ? params.b_broken : params.b_ub) * dus;
        const double cap = (broken ? params.f_broken : params.f_ub) * ref_fn();
        fs_ref = std::clamp(fs_ref, -cap, cap);
      }
      loop.samples.push_back({us, h.shear_force.x(), fs_ref, h.plastic_overlap, h.plastic_overlap,
                              static_cast<int>(h.state), static_cast<int>(ref_state)});
    }
  }
  finish(loop);
  return loop;
}

std::vector<ContactLoop> standard_contact_loops(const Law::Params& p, double r, int steps) {
  const Constants c = constants(p, r);
  // Scales from the parameters, so the loops stay meaningful for any calibration: the elastic
  // overlap of a bond at 10 N, and the bond's tensile failure overlap s_t A_b / k_b.
  const double d10 =
      analytic::Power2BondedContact{c.k_c, c.k_b, p.b_b, p.h_p}.overlap_for_force(10);
  const double d_fail = p.s_t * c.area / c.k_b;
  const double u0 = 4.0 * (d10 + d_fail);  // bonded after pre-compression (as in genesis)
  const double up = d10 / (1.0 - p.p_b);   // total overlap that loads the bond to ≈ 10 N

  std::vector<ContactLoop> loops;
  // Fig 6 in one history: bonded load / unload into tension / reload; tension to failure; the
  // broken contact reloaded (crack closes) and unloaded until the pair separates; then a fresh
  // unbonded contact loaded, unloaded and reloaded.
  loops.push_back(run_normal_loop("normal: bonded -> broken -> separated -> unbonded", p,
                                  State::bonded, r,
                                  {u0, u0 + up, u0 + up - 1.5 * d10, u0 + up, u0 - 3.0 * d_fail,
                                   u0 + 2.5 * up, -0.2 * up, 1.5 * up, 0.8 * up, 2.0 * up},
                                  steps));
  loops.push_back(run_normal_loop("normal: unbonded load/unload/reload", p, State::unbonded, r,
                                  {0.0, 3.0 * up, 1.5 * up, 4.0 * up, 0.5 * up, 5.0 * up}, steps));
  // Shear: unbonded to Coulomb slip and back (eqs 4, 5); bonded with the h_p reduction to shear
  // failure, then the broken contact's Coulomb limit (eqs 8a, 8b, 9, 13).
  const double delta = up;
  const double fn_ub = c.k_c * delta * delta;
  const double slip_ub = p.f_ub * fn_ub / (c.k_c * delta / p.b_ub);
  loops.push_back(run_shear_loop("shear: unbonded slip (eqs 4, 5)", p, State::unbonded, r, delta,
                                 {0.0, 2.0 * slip_ub, 0.5 * slip_ub, -2.0 * slip_ub, 0.0}, steps));
  const double k_bonded = (c.k_c * delta + c.k_b) / p.b_b;
  const double fn_b = (c.k_c * delta + c.k_b) * delta;
  const double fail_b = (p.C * c.area + p.f_b * fn_b) / ((1.0 - p.h_p) * k_bonded);
  loops.push_back(
      run_shear_loop("shear: bonded to failure (eqs 8, 9, 13)", p, State::bonded, r, delta,
                     {0.0, 0.5 * fail_b, 0.2 * fail_b, 1.5 * fail_b, 0.5 * fail_b}, steps));
  return loops;
}

}  // namespace grainwave::verification
