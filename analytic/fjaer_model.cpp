#include "analytic/fjaer_model.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analytic/cvode_integrator.hpp"
#include "analytic/gsl_error_guard.hpp"
#include "analytic/table_interpolation.hpp"
#include "common/nan.hpp"

namespace grainwave::analytic {

// ---- Dynamic moduli sources ---------------------------------------------------------------

DynamicModuli DynamicModuli::function(Function f) {
  DynamicModuli d;
  d.f_ = std::move(f);
  return d;
}

DynamicModuli DynamicModuli::constant(double youngs_modulus, double poisson_ratio) {
  return function([=](double, double) { return ElasticPair{youngs_modulus, poisson_ratio}; });
}

DynamicModuli DynamicModuli::power_law(double e0, double e1, double sigma0, double exponent,
                                       double poisson_ratio) {
  if (!(sigma0 > 0.0)) throw std::invalid_argument("dynamic moduli: sigma_0 must be positive");
  return function([=](double sz, double sx) {
    const double sm = std::max((sz + 2.0 * sx) / 3.0, 0.0);
    return ElasticPair{e0 + e1 * std::pow(sm / sigma0, exponent), poisson_ratio};
  });
}

DynamicModuli DynamicModuli::from_emt(EmtModel model, GrainProperties grain, PackProperties pack) {
  return function([model = std::move(model), grain, pack = std::move(pack)](double sz, double sx) {
    const EffectiveModuli m =
        effective_moduli(model, grain, pack, std::max((sz + 2.0 * sx) / 3.0, 0.0));
    return ElasticPair{m.youngs_modulus, m.poisson_ratio};
  });
}

DynamicModuli DynamicModuli::table(std::span<const double> stress, std::span<const double> youngs,
                                   std::span<const double> poisson, TableStress variable) {
  const TableInterpolation e(stress, youngs);
  const TableInterpolation nu(stress, poisson);
  return function([e, nu, variable](double sz, double sx) {
    const double s = variable == TableStress::mean ? (sz + 2.0 * sx) / 3.0 : sz;
    return ElasticPair{e(s), nu(s)};
  });
}

// ---- Paths ------------------------------------------------------------------------------------

namespace {

std::string leg_kind_name(LegKind kind) {
  switch (kind) {
    case LegKind::hydrostatic:
      return "hydrostatic";
    case LegKind::triaxial:
      return "triaxial";
    case LegKind::uniaxial_strain:
      return "uniaxial-strain";
  }
  return "unknown";
}

}  // namespace

std::optional<LegKind> leg_kind_from_name(std::string_view name) {
  for (LegKind k : {LegKind::hydrostatic, LegKind::triaxial, LegKind::uniaxial_strain})
    if (leg_kind_name(k) == name) return k;
  return std::nullopt;
}

std::string event_name(FjaerEvent event) {
  switch (event) {
    case FjaerEvent::none:
      return "";
    case FjaerEvent::start:
      return "start";
    case FjaerEvent::reversal:
      return "reversal";
    case FjaerEvent::leg_start:
      return "leg-start";
    case FjaerEvent::peak:
      return "peak";
    case FjaerEvent::virgin_regained:
      return "virgin";
  }
  return "";
}

namespace {

FjaerPath make_path(LegKind kind, double start, std::vector<double> targets, int samples) {
  FjaerPath path{{start, std::nullopt}, {}};
  for (double t : targets) path.legs.push_back({kind, t, samples});
  return path;
}

}  // namespace

FjaerPath FjaerPath::hydrostatic(double start, std::vector<double> targets, int samples) {
  return make_path(LegKind::hydrostatic, start, std::move(targets), samples);
}
FjaerPath FjaerPath::triaxial(double confining, std::vector<double> targets, int samples) {
  return make_path(LegKind::triaxial, confining, std::move(targets), samples);
}
FjaerPath FjaerPath::uniaxial_strain(double start, std::vector<double> targets, int samples) {
  return make_path(LegKind::uniaxial_strain, start, std::move(targets), samples);
}

// ---- The model --------------------------------------------------------------------------------

namespace {

enum { kSz, kSx, kEz, kEx };  // state layout

// Memory of one non-elastic term (docs/theory.md §4.4). s_virgin is the level at which virgin
// behaviour resumes on reloading: the value of s when the last unloading started from virgin
// loading. On a virgin branch where s rises monotonically this is the previous maximum of
// docs/theory.md; past a peak (strain softening, s falling while the leg still loads) it is the
// lower reversal value, where a post-peak reloading curve rejoins the softening branch.
struct Memory {
  enum class Mode { virgin, unloading, reloading };
  Mode mode = Mode::virgin;
  double s_virgin = 0.0;
  double s_rev = 0.0;

  double chi(double s, double kappa_u) const {
    switch (mode) {
      case Mode::virgin:
        return 1.0;
      case Mode::unloading: {
        const double scale = std::max(std::abs(s_rev), std::numeric_limits<double>::min());
        return std::min(1.0, kappa_u * std::abs(s - s_rev) / scale);
      }
      case Mode::reloading: {
        const double span = s_virgin - s_rev;
        if (!(span > 0.0)) return 1.0;
        return std::clamp((s - s_rev) / span, 0.0, 1.0);
      }
    }
    return 1.0;
  }
  // Root of the unloading factor's saturation, κ_u |s − s_rev| = |s_rev| (negative before).
  double saturation(double s, double kappa_u) const {
    return kappa_u * std::abs(s - s_rev) - std::abs(s_rev);
  }
  // At a reversal of the loading direction (direction = the new one).
  void reverse(double s, int direction) {
    s_rev = s;
    if (direction < 0) {
      if (mode == Mode::virgin) s_virgin = s;
      mode = Mode::unloading;
    } else {
      mode = s >= s_virgin ? Mode::virgin : Mode::reloading;
    }
  }
};

struct History {
  Memory a;  // governed by σ_ref
  Memory b;  // governed by the deviator σ_z − σ_x
  int direction = +1;
};

// Everything known at one state of one leg.
struct Evaluation {
  ElasticPair dynamic;
  double p, inv_p, q, chi_a, chi_b;
  std::array<double, 4> rate;  // d(σ_z, σ_x, ε_z, ε_x)/dτ, τ = path length of the control
};

class Evaluator {
 public:
  Evaluator(const FjaerParameters& par, const DynamicModuli& dyn) : par_(par), dyn_(dyn) {}

  double sigma_ref(const double* y) const {
    return par_.sigma_ref == FjaerParameters::ReferenceStress::mean ? (y[kSz] + 2.0 * y[kSx]) / 3.0
                                                                    : y[kSz];
  }
  static double gamma(const double* y) { return y[kEz] - y[kEx]; }
  static double deviator(const double* y) { return y[kSz] - y[kSx]; }
  static double control(LegKind kind, const double* y) {
    return kind == LegKind::hydrostatic ? (y[kSz] + 2.0 * y[kSx]) / 3.0 : y[kEz];
  }

  Evaluation operator()(const double* y, LegKind kind, int direction,
                        const History& history) const {
    ++evaluations;
    Evaluation ev{};
    ev.dynamic = dyn_(y[kSz], y[kSx]);
    const double e_d = ev.dynamic.youngs_modulus;
    const double nu_d = ev.dynamic.poisson_ratio;
    if (!(e_d > 0.0) || !(nu_d > -1.0 && nu_d < 0.5)) {
      throw std::domain_error("Fjaer model: dynamic moduli out of range (E_d = " +
                              std::to_string(e_d) + " Pa, nu_d = " + std::to_string(nu_d) + ")");
    }
    const double s_a = sigma_ref(y);
    const double g = gamma(y);
    const double sm = (y[kSz] + 2.0 * y[kSx]) / 3.0;

    ev.inv_p = par_.inv_p0 + par_.p1 * s_a;
    ev.p = 1.0 / ev.inv_p;
    if (par_.term_a && !(ev.inv_p > 0.0)) {
      throw std::domain_error("Fjaer model: 1/P = 1/P_0 + P_1 sigma_ref = " +
                              std::to_string(ev.inv_p) + " Pa is not positive");
    }
    ev.q = 0.0;
    if (par_.term_b && par_.d != 0.0 && g != 0.0) {
      if (!(sm > 0.0)) {
        throw std::domain_error("Fjaer model: term (b) needs sigma_m > 0, got " +
                                std::to_string(sm) + " Pa");
      }
      ev.q = par_.d * g / std::sqrt(sm);
    }
    ev.chi_a = history.a.chi(s_a, par_.kappa_u);
    ev.chi_b = history.b.chi(deviator(y), par_.kappa_u);
    const double pa = par_.term_a ? ev.p * ev.chi_a : 0.0;
    const double qb = par_.term_b ? ev.q * ev.chi_b : 0.0;

    // Unknowns x = (dσ_z/E_d, dσ_x/E_d, dε_z, dε_x) — stresses scaled by E_d so that every
    // entry is O(1): A dε − B dσ = 0 plus the leg's two constraints.
    const double pe = pa * e_d;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    m(0, 0) = -(1.0 + pe);
    m(0, 1) = 2.0 * nu_d + 2.0 * par_.nu_a * pe;
    m(0, 2) = 1.0 - qb;
    m(1, 0) = nu_d + par_.nu_a * pe;
    m(1, 1) = -((1.0 - nu_d) + (1.0 - par_.nu_a) * pe);
    m(1, 2) = 0.5 * par_.beta_d * qb;
    m(1, 3) = 1.0;
    const double dir = direction;
    switch (kind) {
      case LegKind::hydrostatic:  // dσ_z = dσ_x = ±1
        m(2, 0) = 1.0;
        m(3, 1) = 1.0;
        rhs(2) = dir / e_d;
        rhs(3) = dir / e_d;
        break;
      case LegKind::triaxial:  // dε_z = ±1, dσ_x = 0
        m(2, 2) = 1.0;
        m(3, 1) = 1.0;
        rhs(2) = dir;
        break;
      case LegKind::uniaxial_strain:  // dε_z = ±1, dε_x = 0
        m(2, 2) = 1.0;
        m(3, 3) = 1.0;
        rhs(2) = dir;
        break;
    }
    Eigen::FullPivLU<Eigen::Matrix4d> lu(m);
    lu.setThreshold(1e-12);
    if (!lu.isInvertible()) {
      throw std::domain_error(
          "Fjaer model: singular increment (the static stiffness vanishes on a stress-controlled "
          "leg, or the state is far outside the model's range) at sigma_m = " +
          std::to_string(sm) + " Pa");
    }
    Eigen::Vector4d x = lu.solve(rhs);
    x(0) *= e_d;
    x(1) *= e_d;
    for (int i = 0; i < 4; ++i) ev.rate[static_cast<std::size_t>(i)] = x(i);
    return ev;
  }

  mutable long evaluations = 0;

 private:
  const FjaerParameters& par_;
  const DynamicModuli& dyn_;
};

void validate(const FjaerParameters& p) {
  auto require = [](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument(std::string("Fjaer parameters: ") + message);
  };
  require(std::isfinite(p.inv_p0) && std::isfinite(p.p1), "1/P_0 and P_1 must be finite");
  require(std::isfinite(p.d) && p.d >= 0.0, "D must be >= 0");
  require(std::isfinite(p.beta_d) && p.beta_d >= 0.0, "beta_d must be >= 0");
  require(p.nu_a > -1.0 && p.nu_a < 0.5, "nu_a must lie in (-1, 0.5)");
  require(p.kappa_u > 0.0, "kappa_u must be > 0");
}

void validate(const FjaerPath& path) {
  if (!(path.start.stress >= 0.0)) {
    throw std::invalid_argument("Fjaer path: the starting hydrostatic stress must be >= 0");
  }
  if (path.start.preconsolidation && *path.start.preconsolidation < path.start.stress) {
    throw std::invalid_argument("Fjaer path: preconsolidation stress below the starting stress");
  }
  if (path.legs.empty()) throw std::invalid_argument("Fjaer path: no legs");
  for (const Leg& leg : path.legs) {
    if (!std::isfinite(leg.target)) throw std::invalid_argument("Fjaer path: target not finite");
    if (leg.output_at.empty() && leg.samples < 1) {
      throw std::invalid_argument("Fjaer path: a leg needs at least one sample");
    }
    if (leg.kind == LegKind::hydrostatic && !(leg.target >= 0.0)) {
      throw std::invalid_argument("Fjaer path: hydrostatic targets must be >= 0");
    }
  }
}

FjaerSample make_sample(int leg_index, LegKind kind, FjaerEvent event, const double* y,
                        const Evaluation& ev, int direction) {
  FjaerSample s{};
  s.leg = leg_index;
  s.kind = kind;
  s.event = event;
  s.control = Evaluator::control(kind, y);
  s.sigma_z = y[kSz];
  s.sigma_x = y[kSx];
  s.eps_z = y[kEz];
  s.eps_x = y[kEx];
  s.sigma_m = (y[kSz] + 2.0 * y[kSx]) / 3.0;
  s.eps_v = y[kEz] + 2.0 * y[kEx];
  s.gamma = y[kEz] - y[kEx];
  const double e = ev.dynamic.youngs_modulus;
  const double nu = ev.dynamic.poisson_ratio;
  s.e_dynamic = e;
  s.nu_dynamic = nu;
  s.k_dynamic = e / (3.0 * (1.0 - 2.0 * nu));
  s.g_dynamic = e / (2.0 * (1.0 + nu));
  s.h_dynamic = e * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
  // Tangents with respect to the control variable (rate is per unit path length).
  s.dsigma_z = ev.rate[kSz] * direction;
  s.dsigma_x = ev.rate[kSx] * direction;
  s.deps_z = ev.rate[kEz] * direction;
  s.deps_x = ev.rate[kEx] * direction;
  s.k_static = s.e_static = s.h_static = s.nu_static = s.p_eq24 = kNaN;
  switch (kind) {
    case LegKind::hydrostatic:
      s.k_static = (s.dsigma_z + 2.0 * s.dsigma_x) / 3.0 / (s.deps_z + 2.0 * s.deps_x);  // eq 14
      s.p_eq24 = (1.0 / s.k_static - 1.0 / s.k_dynamic) / 3.0;                           // eq 24
      break;
    case LegKind::triaxial:
      s.e_static = s.dsigma_z / s.deps_z;  // eq 17
      s.nu_static = -s.deps_x / s.deps_z;  // eq 18
      break;
    case LegKind::uniaxial_strain:
      s.h_static = s.dsigma_z / s.deps_z;                    // eq 22
      s.nu_static = s.dsigma_x / (s.dsigma_x + s.dsigma_z);  // eq 21
      break;
  }
  s.p = ev.p;
  s.inv_p = ev.inv_p;
  s.q = ev.q;
  s.chi_a = ev.chi_a;
  s.chi_b = ev.chi_b;
  return s;
}

// Control values (as path lengths τ from the leg start) at which a leg is sampled.
std::vector<double> output_lengths(const Leg& leg, double control_start, int direction) {
  const double length = std::abs(leg.target - control_start);
  std::vector<double> taus;
  if (leg.output_at.empty()) {
    for (int i = 1; i < leg.samples; ++i) taus.push_back(length * i / leg.samples);
    taus.push_back(length);  // exactly: length·n/n may round above length
    return taus;
  }
  double previous = 0.0;
  for (double c : leg.output_at) {
    const double tau = (c - control_start) * direction;
    if (tau < -1e-12 * std::max(length, 1.0) || tau > length * (1.0 + 1e-12) + 1e-300 ||
        tau < previous) {
      throw std::invalid_argument(
          "Fjaer path: output points must lie between a leg's start and target, in order");
    }
    previous = std::clamp(tau, 0.0, length);
    taus.push_back(previous);
  }
  return taus;
}

// Runs legs with either integrator; they share everything but the stepping.
class PathRunner {
 public:
  PathRunner(const FjaerParameters& par, const DynamicModuli& dyn, const FjaerSolverOptions& opt)
      : par_(par), eval_(par, dyn), opt_(opt) {}

  FjaerResult run(const FjaerPath& path) {
    y_ = {path.start.stress, path.start.stress, 0.0, 0.0};
    const double s_a = eval_.sigma_ref(y_.data());
    history_.a.s_virgin = std::max(s_a, path.start.preconsolidation.value_or(s_a));
    if (history_.a.s_virgin > s_a) {  // loaded before to the preconsolidation stress, unloaded
      history_.a.mode = Memory::Mode::reloading;
      history_.a.s_rev = s_a;
    }
    for (std::size_t i = 0; i < path.legs.size(); ++i) {
      run_leg(static_cast<int>(i), path.legs[i]);
    }
    result_.rhs_evaluations = eval_.evaluations;
    return std::move(result_);
  }

 private:
  void record(FjaerEvent event) {
    const Evaluation ev = eval_(y_.data(), leg_.kind, direction_, history_);
    result_.samples.push_back(make_sample(leg_index_, leg_.kind, event, y_.data(), ev, direction_));
  }

  void run_leg(int index, const Leg& leg) {
    leg_index_ = index;
    leg_ = leg;
    const double c0 = Evaluator::control(leg.kind, y_.data());
    const int direction = leg.target >= c0 ? +1 : -1;
    FjaerEvent event = index == 0 ? FjaerEvent::start : FjaerEvent::leg_start;
    if (direction != history_.direction) {
      history_.a.reverse(eval_.sigma_ref(y_.data()), direction);
      history_.b.reverse(Evaluator::deviator(y_.data()), direction);
      history_.direction = direction;
      event = FjaerEvent::reversal;
    }
    direction_ = direction;
    record(event);
    const std::vector<double> taus = output_lengths(leg, c0, direction);
    const double length = std::abs(leg.target - c0);
    if (length == 0.0) return;
    if (opt_.method == FjaerSolverOptions::Method::cvode) {
      run_cvode(taus, length);
    } else {
      run_rk4(taus);
    }
  }

  // Root functions (inactive ones are constants, never crossing):
  //   0 s_a reaches s_virgin on reloading (dir +1)   1 the same for s_b
  //   2 unloading factor of term a saturates (+1)    3 the same for term b
  //   4 peak of σ_z − σ_x on a strain-controlled loading leg (dir −1)
  //   5, 6 σ_z, σ_x fall to zero: the end of the model's (compressive) domain (dir −1)
  static constexpr int kRoots = 7;

  void roots(const double* y, double* g) const {
    const double s_a = eval_.sigma_ref(y);
    const double s_b = Evaluator::deviator(y);
    const Memory& a = history_.a;
    const Memory& b = history_.b;
    g[0] = a.mode == Memory::Mode::reloading ? s_a - a.s_virgin : -1.0;
    g[1] = b.mode == Memory::Mode::reloading ? s_b - b.s_virgin : -1.0;
    g[2] = a.mode == Memory::Mode::unloading ? a.saturation(s_a, par_.kappa_u) : -1.0;
    g[3] = b.mode == Memory::Mode::unloading ? b.saturation(s_b, par_.kappa_u) : -1.0;
    g[4] = 1.0;
    if (leg_.kind != LegKind::hydrostatic && direction_ > 0) {
      const Evaluation ev = eval_(y, leg_.kind, direction_, history_);
      g[4] = ev.rate[kSz] - ev.rate[kSx];
    }
    // Stress-controlled legs cannot leave the domain; the lateral stress is fixed on triaxial
    // legs. A trial state may cross zero inside a step: the root, not the RHS, ends the path.
    g[5] = leg_.kind != LegKind::hydrostatic ? y[kSz] : 1.0;
    g[6] = leg_.kind == LegKind::uniaxial_strain ? y[kSx] : 1.0;
  }

  // Returns true when the leg ends here (stop_at_peak).
  bool handle_roots(const std::vector<int>& found) {
    if (found[5] || found[6]) {
      throw std::domain_error(
          "Fjaer model: " + std::string(found[5] ? "the axial" : "the lateral") +
          " stress fell to zero at eps_z = " + std::to_string(y_[kEz]) +
          (result_.peaks.empty() ? std::string()
                                 : " (softening past the peak at eps_z = " +
                                       std::to_string(result_.peaks.back().eps_z) + ")") +
          "; the model holds for compressive states only: end the leg earlier or stop at the "
          "peak");
    }
    if (found[0]) history_.a.mode = Memory::Mode::virgin;
    if (found[1]) history_.b.mode = Memory::Mode::virgin;
    if (found[0] || found[1]) record(FjaerEvent::virgin_regained);
    if (found[4]) {
      result_.peaks.push_back({leg_index_, y_[kSz], y_[kSx], y_[kEz], y_[kEx]});
      record(FjaerEvent::peak);
      return leg_.stop_at_peak;
    }
    return false;
  }

  void run_cvode(const std::vector<double>& taus, double length) {
    CvodeIntegrator::Options options;
    options.relative_tolerance = opt_.relative_tolerance;
    // Absolute tolerances: stresses in Pa, strains dimensionless.
    options.absolute_tolerance = {1e-6, 1e-6, 1e-15, 1e-15};
    CvodeIntegrator cvode(
        4,
        [this](double, const double* y, double* ydot) {
          const Evaluation ev = eval_(y, leg_.kind, direction_, history_);
          std::copy(ev.rate.begin(), ev.rate.end(), ydot);
        },
        options, kRoots, [this](double, const double* y, double* g) { roots(y, g); },
        {+1, +1, +1, +1, -1, -1, -1});
    double t = 0.0;
    cvode.restart(t, y_.data());
    int events_here = 0;
    for (double tau : taus) {
      while (t < tau) {
        const CvodeIntegrator::Result r = cvode.advance(tau, length, y_.data());
        events_here = r.t > t ? 0 : events_here + 1;
        if (events_here > 10) throw std::runtime_error("Fjaer model: events do not advance");
        t = r.t;
        if (r.at_root()) {
          if (handle_roots(r.roots_found)) return;
          cvode.restart(t, y_.data());
        }
      }
      record(FjaerEvent::none);
    }
  }

  void run_rk4(const std::vector<double>& taus) {
    std::array<double, 4> k1{}, k2{}, k3{}, k4{}, tmp{};
    auto rate = [&](const std::array<double, 4>& y, std::array<double, 4>& k) {
      k = eval_(y.data(), leg_.kind, direction_, history_).rate;
    };
    double t = 0.0;
    double previous_peak_rate = kNaN;
    for (double tau : taus) {
      const int steps = std::max(1, opt_.rk4_steps_per_sample);
      const double h = (tau - t) / steps;
      for (int n = 0; n < steps && h > 0.0; ++n) {
        rate(y_, k1);
        for (int i = 0; i < 4; ++i) tmp[i] = y_[i] + 0.5 * h * k1[i];
        rate(tmp, k2);
        for (int i = 0; i < 4; ++i) tmp[i] = y_[i] + 0.5 * h * k2[i];
        rate(tmp, k3);
        for (int i = 0; i < 4; ++i) tmp[i] = y_[i] + h * k3[i];
        rate(tmp, k4);
        for (int i = 0; i < 4; ++i) y_[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        // Events at step ends: the memory factors are clamped, so a late switch costs O(h²).
        std::array<double, kRoots> g{};
        roots(y_.data(), g.data());
        std::vector<int> found(kRoots, 0);
        found[0] = g[0] >= 0.0;
        found[1] = g[1] >= 0.0;
        found[4] = previous_peak_rate > 0.0 && g[4] <= 0.0;
        previous_peak_rate = g[4];
        found[5] = g[5] < 0.0;
        found[6] = g[6] < 0.0;
        if (handle_roots(found)) return;
      }
      t = tau;
      record(FjaerEvent::none);
    }
  }

  const FjaerParameters& par_;
  Evaluator eval_;
  FjaerSolverOptions opt_;
  History history_;
  std::array<double, 4> y_{};
  Leg leg_{LegKind::hydrostatic, 0.0};
  int leg_index_ = 0;
  int direction_ = +1;
  FjaerResult result_;
};

}  // namespace

FjaerModel::FjaerModel(FjaerParameters parameters, DynamicModuli dynamic)
    : parameters_(parameters), dynamic_(std::move(dynamic)) {
  validate(parameters_);
}

FjaerResult FjaerModel::run(const FjaerPath& path, const FjaerSolverOptions& options) const {
  validate(path);
  return PathRunner(parameters_, dynamic_, options).run(path);
}

TriaxialSummary triaxial_summary(const FjaerModel& model, double confining, double max_axial_strain,
                                 const FjaerSolverOptions& options) {
  TriaxialSummary summary{false, {}, kNaN, kNaN};
  FjaerPath to_peak = FjaerPath::triaxial(confining, {max_axial_strain}, 100);
  to_peak.legs[0].stop_at_peak = true;
  const FjaerResult full = model.run(to_peak, options);
  if (full.peaks.empty()) return summary;
  summary.peak_found = true;
  summary.peak = full.peaks.front();
  const double half = 0.5 * (summary.peak.sigma_z - summary.peak.sigma_x);

  // Bracket the 50 % point on the pre-peak branch, then solve deviator(ε_z) = half with Brent.
  double lo = 0.0;
  double hi = summary.peak.eps_z;
  for (const FjaerSample& s : full.samples) {
    if (s.eps_z >= summary.peak.eps_z) break;
    if (s.sigma_z - s.sigma_x < half) lo = s.eps_z;
  }
  struct Context {
    const FjaerModel* model;
    double confining, half;
    const FjaerSolverOptions* options;
    FjaerSample at(double eps) const {
      FjaerPath path = FjaerPath::triaxial(confining, {eps});
      path.legs[0].output_at = {eps};
      return model->run(path, *options).samples.back();
    }
  } ctx{&model, confining, half, &options};
  gsl_function f;
  f.function = [](double eps, void* p) {
    const FjaerSample s = static_cast<const Context*>(p)->at(eps);
    return s.sigma_z - s.sigma_x - static_cast<const Context*>(p)->half;
  };
  f.params = &ctx;
  const GslErrorGuard guard;
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  double root = 0.5 * (lo + hi);
  if (gsl_root_fsolver_set(solver, &f, lo, hi) == GSL_SUCCESS) {
    for (int i = 0; i < 100; ++i) {
      if (gsl_root_fsolver_iterate(solver) != GSL_SUCCESS) break;
      root = gsl_root_fsolver_root(solver);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver),
                                 0.0, 1e-12) == GSL_SUCCESS) {
        break;
      }
    }
  }
  gsl_root_fsolver_free(solver);
  const FjaerSample s50 = ctx.at(root);
  summary.e50 = s50.e_static;
  summary.nu50 = s50.nu_static;
  return summary;
}

}  // namespace grainwave::analytic
