#include "analytic/plastic_overlap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analytic/cvode_integrator.hpp"

namespace grainwave::analytic {

PlasticOverlapLaw PlasticOverlapLaw::unbonded(double k_c, double p_a, double p_b, double p_c) {
  PlasticOverlapLaw law;
  law.kind = Kind::unbonded_eq3;
  law.k_c = k_c;
  law.p_a = p_a;
  law.p_b = p_b;
  law.p_c = p_c;
  return law;
}

PlasticOverlapLaw PlasticOverlapLaw::bonded(double k_c, double k_b, double p_b) {
  PlasticOverlapLaw law;
  law.kind = Kind::bonded_eq7;
  law.k_c = k_c;
  law.k_b = k_b;
  law.p_b = p_b;
  return law;
}

double PlasticOverlapLaw::normal_force(double elastic_overlap) const {
  const double d = elastic_overlap;
  if (d > 0.0) return k_c * d * d + k_b * d;  // eqs (1), (6)
  return kind == Kind::bonded_eq7 ? k_b * d : 0.0;
}

double PlasticOverlapLaw::plastic_fraction(double elastic_overlap) const {
  if (kind == Kind::bonded_eq7) {
    // Eq (7): plastic only while |F_n| grows; for du_n > 0 that is compression (δ > 0).
    return elastic_overlap > 0.0 ? p_b : 0.0;
  }
  if (elastic_overlap <= 0.0 && !literal_gap_rule) return 0.0;
  const double amplitude = reading == PlasticFractionReading::difference ? p_a - p_b : p_a * p_b;
  return p_b + amplitude / (p_c * normal_force(elastic_overlap) + 1.0);  // eq (3)
}

namespace {

void validate(const PlasticOverlapLaw& law) {
  if (!(law.k_c > 0.0) || law.k_b < 0.0) {
    throw std::invalid_argument("PlasticOverlapLaw: need k_c > 0 and k_b >= 0");
  }
  if (law.p_b < 0.0 || law.p_b >= 1.0) {
    throw std::invalid_argument("PlasticOverlapLaw: p_b must lie in [0, 1)");
  }
  if (law.kind == PlasticOverlapLaw::Kind::unbonded_eq3) {
    if (law.p_c < 0.0) throw std::invalid_argument("PlasticOverlapLaw: p_c must be >= 0");
    PlasticOverlapLaw probe = law;
    probe.literal_gap_rule = true;
    const double f0 = probe.plastic_fraction(0.0);
    if (f0 < 0.0 || f0 >= 1.0) {
      throw std::invalid_argument("PlasticOverlapLaw: plastic fraction at F = 0 is " +
                                  std::to_string(f0) + ", must lie in [0, 1)");
    }
  }
}

}  // namespace

PlasticOverlapPath::PlasticOverlapPath(PlasticOverlapLaw law, double start_total_overlap,
                                       double start_plastic_overlap)
    : law_(law), start_total_(start_total_overlap), start_plastic_(start_plastic_overlap) {
  validate(law_);
}

OverlapState PlasticOverlapPath::at(double total_overlap) const {
  const double u[1] = {total_overlap};
  return along(u).front();
}

std::vector<OverlapState> PlasticOverlapPath::along(std::span<const double> total_overlaps) const {
  std::vector<OverlapState> states;
  states.reserve(total_overlaps.size());
  if (total_overlaps.empty()) return states;
  for (std::size_t i = 0; i < total_overlaps.size(); ++i) {
    const double previous = i == 0 ? start_total_ : total_overlaps[i - 1];
    if (total_overlaps[i] < previous) {
      throw std::invalid_argument(
          "PlasticOverlapPath: total overlaps must not decrease (monotonic loading only)");
    }
  }
  auto state_at = [&](double u, double delta) {
    return OverlapState{u, u - delta, delta, law_.normal_force(delta)};
  };

  // The plastic fraction jumps at δ = 0 unless the literal gap rule is used, so a closing gap
  // (δ < 0, elastic: dδ/du = 1) is crossed in closed form and CVODE starts at δ = 0.
  double u0 = start_total_;
  double delta0 = start_total_ - start_plastic_;
  const double gap_rate = 1.0 - law_.plastic_fraction(-1.0);  // dδ/du while δ < 0
  const double u_contact = delta0 < 0.0 ? u0 - delta0 / gap_rate : u0;

  // Scale for the absolute tolerance: the largest elastic overlap reached (bounded by Δu).
  const double scale =
      std::max({std::abs(delta0), std::abs(total_overlaps.back() - start_total_), 1e-300});
  CvodeIntegrator::Options options;
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = {1e-15 * scale};
  CvodeIntegrator cvode(
      1,
      [this](double, const double* y, double* ydot) {
        ydot[0] = 1.0 - law_.plastic_fraction(y[0]);
      },
      options);
  bool started = false;
  double u_now = u_contact;
  double delta[1] = {std::max(delta0, 0.0)};

  for (double u : total_overlaps) {
    if (u <= u_contact) {  // still inside the closing gap
      states.push_back(state_at(u, delta0 + gap_rate * (u - u0)));
      continue;
    }
    if (!started) {
      cvode.restart(u_contact, delta);
      started = true;
    }
    if (u > u_now) {
      u_now = cvode.advance(u, u, delta).t;
    }
    states.push_back(state_at(u, delta[0]));
  }
  return states;
}

double overlap_for_elastic_overlap(const PlasticOverlapLaw& law, double elastic_overlap) {
  validate(law);
  if (law.kind != PlasticOverlapLaw::Kind::unbonded_eq3 || law.k_b != 0.0) {
    throw std::invalid_argument("overlap_for_elastic_overlap: closed form is for eq (3), k_b = 0");
  }
  const double d = std::max(elastic_overlap, 0.0);
  PlasticOverlapLaw literal = law;
  literal.literal_gap_rule = true;
  const double a = 1.0 - literal.plastic_fraction(0.0);
  const double b = 1.0 - law.p_b;
  const double c = law.p_c * law.k_c;
  if (c == 0.0) return d / a;  // constant fraction f_p(0)
  return d / b + (1.0 - a / b) * std::atan(d * std::sqrt(b * c / a)) / std::sqrt(a * b * c);
}

}  // namespace grainwave::analytic
