#pragma once
// Exact reference for the paper's plastic-overlap laws along a monotonic loading path: the DEM's
// incremental update (one Δu_n per time step) must converge to this as Δt → 0.
//
// Eq (3) (unbonded and broken contacts), read as in docs/theory.md §1.1:
//     du_{n,p} = f_p(F_n) du_n   for du_n > 0,   f_p(F) = p_b + A / (1 + p_c F),
//     A = p_a − p_b (default reading) or p_a p_b (the literal alternative reading).
// Eq (7) (bonded contacts, "explained intent" of docs/theory.md §1.2): f_p = p_b while |F_n| grows,
//     0 while it shrinks (for increasing u_n: plastic in compression, elastic in tension).
// F_n(δ) = k_c δ² + k_b δ for δ > 0 (k_b = 0 for eq 3), F_n = k_b δ for δ ≤ 0, δ = u_n − u_{n,p}.
//
// Along increasing u_n the elastic overlap obeys dδ/du_n = 1 − f_p(F_n(δ)); this is integrated
// with CVODE (relative tolerance 1e-12). For eq (3) with k_b = 0 the inverse map has a closed
// form (integrate du/dδ = (1 + c δ²)/(a + b c δ²), c = p_c k_c, a = 1 − f_p(0), b = 1 − p_b):
//     u_n − u_n(δ=0) = δ/b + (1 − a/b) arctan(δ sqrt(bc/a)) / sqrt(abc),
// exposed as overlap_for_elastic_overlap() so the CVODE solution can be checked against it.
//
// Gap rule (docs/theory.md §1.1 "open detail"): by default eq (3) acts only while δ > 0; with
// literal_gap_rule it also acts while a gap is closing (δ ≤ 0, F_n = 0, f_p = f_p(0)).
// Units: SI; p_c in 1/N.
#include <span>
#include <vector>

namespace grainwave::analytic {

enum class PlasticFractionReading { difference, product };

struct PlasticOverlapLaw {
  enum class Kind { unbonded_eq3, bonded_eq7 };
  Kind kind = Kind::unbonded_eq3;
  double k_c = 0.0;  // N/m²
  double k_b = 0.0;  // N/m (bonded only)
  double p_a = 0.9;
  double p_b = 0.3;
  double p_c = 0.15;  // 1/N
  PlasticFractionReading reading = PlasticFractionReading::difference;
  bool literal_gap_rule = false;

  static PlasticOverlapLaw unbonded(double k_c, double p_a = 0.9, double p_b = 0.3,
                                    double p_c = 0.15);
  static PlasticOverlapLaw bonded(double k_c, double k_b, double p_b = 0.3);

  double normal_force(double elastic_overlap) const;
  // Plastic fraction of an overlap increase at elastic overlap δ (loading, du_n > 0).
  double plastic_fraction(double elastic_overlap) const;
};

struct OverlapState {
  double total_overlap;    // u_n
  double plastic_overlap;  // u_{n,p}
  double elastic_overlap;  // δ = u_n − u_{n,p}
  double normal_force;     // F_n
};

// The contact state along a monotonic loading path starting at (u_n0, u_{n,p}0).
class PlasticOverlapPath {
 public:
  explicit PlasticOverlapPath(PlasticOverlapLaw law, double start_total_overlap = 0.0,
                              double start_plastic_overlap = 0.0);

  // State at total overlap u_n ≥ u_n0.
  OverlapState at(double total_overlap) const;
  // States at increasing total overlaps (each ≥ u_n0), integrated in one pass.
  std::vector<OverlapState> along(std::span<const double> total_overlaps) const;

  const PlasticOverlapLaw& law() const { return law_; }

 private:
  PlasticOverlapLaw law_;
  double start_total_;
  double start_plastic_;
};

// Closed form (eq 3, k_b = 0, δ ≥ 0): the increase of total overlap needed to take the elastic
// overlap from 0 to δ.
double overlap_for_elastic_overlap(const PlasticOverlapLaw& law, double elastic_overlap);

}  // namespace grainwave::analytic
