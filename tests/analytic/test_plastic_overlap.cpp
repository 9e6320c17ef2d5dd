// The eq (3) / eq (7) plastic-overlap laws integrated along monotonic loading (CVODE), against
// the closed form of docs/theory.md (via plastic_overlap.hpp) and against a DEM-style incremental
// update, which must converge to it at first order.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analytic/contact_laws.hpp"
#include "analytic/plastic_overlap.hpp"

namespace ga = grainwave::analytic;

namespace {
// k_c of two 0.5 mm spheres with a_k = 1.5e5 /m, G_s = 41 GPa, ν_s = 0.1 (docs/theory.md §7.4b).
const double kKc = ga::power2_contact_coefficient(1.5e5, 41e9, 0.1, 0.5e-3, 0.5e-3);
}  // namespace

TEST(PlasticOverlap, PlasticFractionLimits) {
  const ga::PlasticOverlapLaw law = ga::PlasticOverlapLaw::unbonded(kKc);
  EXPECT_NEAR(law.plastic_fraction(1e-12), 0.9, 1e-6);  // p_a at first touch
  EXPECT_NEAR(law.plastic_fraction(1e-3), 0.3, 1e-6);   // p_b for p_c F ≫ 1
  EXPECT_EQ(law.plastic_fraction(-1e-7), 0.0);          // default gap rule: no force, no plasticity
  ga::PlasticOverlapLaw product = law;
  product.reading = ga::PlasticFractionReading::product;
  EXPECT_NEAR(product.plastic_fraction(1e-12), 0.3 + 0.27, 1e-6);  // limits 0.57 → 0.3
}

TEST(PlasticOverlap, CvodeMatchesTheClosedFormInverse) {
  for (auto reading :
       {ga::PlasticFractionReading::difference, ga::PlasticFractionReading::product}) {
    ga::PlasticOverlapLaw law = ga::PlasticOverlapLaw::unbonded(kKc);
    law.reading = reading;
    const ga::PlasticOverlapPath path(law);
    std::vector<double> u;
    for (int i = 1; i <= 40; ++i) u.push_back(1e-7 * i * i);  // up to 1.6e-4 m (F ≈ 1e4 N)
    const std::vector<ga::OverlapState> states = path.along(u);
    for (const ga::OverlapState& s : states) {
      EXPECT_NEAR(ga::overlap_for_elastic_overlap(law, s.elastic_overlap), s.total_overlap,
                  1e-9 * s.total_overlap);
      EXPECT_NEAR(s.plastic_overlap + s.elastic_overlap, s.total_overlap, 1e-18);
      EXPECT_DOUBLE_EQ(s.normal_force, kKc * s.elastic_overlap * s.elastic_overlap);
    }
    // One call per point gives the same as one pass.
    EXPECT_NEAR(path.at(u[17]).elastic_overlap, states[17].elastic_overlap,
                1e-10 * states[17].elastic_overlap);
  }
}

TEST(PlasticOverlap, BondedConstantFractionIsExact) {
  const double k_b = ga::bond_stiffness(4e9, 0.5e-3, 0.5e-3);
  // Start in tension (δ < 0, eq 7: elastic while |F| shrinks), then compress (plastic, p_b).
  const ga::PlasticOverlapPath path(ga::PlasticOverlapLaw::bonded(kKc, k_b), 0.0, 2e-7);
  const ga::OverlapState tension = path.at(1e-7);
  EXPECT_NEAR(tension.elastic_overlap, -1e-7, 1e-19);
  EXPECT_NEAR(tension.normal_force, -1e-7 * k_b, 1e-12);
  const ga::OverlapState loaded = path.at(1.2e-6);
  EXPECT_NEAR(loaded.elastic_overlap, 0.7 * (1.2e-6 - 2e-7), 1e-18);
  EXPECT_NEAR(loaded.plastic_overlap, 2e-7 + 0.3 * 1e-6, 1e-18);
}

TEST(PlasticOverlap, GapRules) {
  // A gap of 1e-7 (δ0 < 0) closing under the default rule stays elastic until contact.
  const ga::PlasticOverlapLaw law = ga::PlasticOverlapLaw::unbonded(kKc);
  const ga::PlasticOverlapPath path(law, 0.0, 1e-7);
  EXPECT_NEAR(path.at(0.5e-7).plastic_overlap, 1e-7, 1e-20);
  const ga::OverlapState s = path.at(1e-6);
  EXPECT_NEAR(ga::overlap_for_elastic_overlap(law, s.elastic_overlap), 1e-6 - 1e-7, 1e-15);
  // The literal rule keeps adding plastic overlap (fraction p_a) while the gap closes.
  ga::PlasticOverlapLaw literal = law;
  literal.literal_gap_rule = true;
  const ga::PlasticOverlapPath literal_path(literal, 0.0, 1e-7);
  EXPECT_NEAR(literal_path.at(0.5e-7).plastic_overlap, 1e-7 + 0.9 * 0.5e-7, 1e-20);
  const double u_contact = 1e-7 / (1.0 - 0.9);
  EXPECT_NEAR(literal_path.at(u_contact).elastic_overlap, 0.0, 1e-20);
}

TEST(PlasticOverlap, IncrementalUpdateConvergesAtFirstOrder) {
  // What the DEM does once per time step: Δu_p = f_p(F_n(old)) Δu_n (eq 3, explicit).
  const ga::PlasticOverlapLaw law = ga::PlasticOverlapLaw::unbonded(kKc);
  const double u_end = 5e-6;
  const double exact = ga::PlasticOverlapPath(law).at(u_end).plastic_overlap;
  auto incremental = [&](int steps) {
    double u_p = 0.0;
    const double du = u_end / steps;
    for (int i = 0; i < steps; ++i) u_p += law.plastic_fraction(i * du - u_p) * du;
    return u_p;
  };
  const double e1 = std::abs(incremental(1000) - exact);
  const double e2 = std::abs(incremental(2000) - exact);
  EXPECT_LT(e1, 1e-2 * exact);
  EXPECT_NEAR(e1 / e2, 2.0, 0.05);
}

TEST(PlasticOverlap, RejectsDecreasingOverlapAndBadLaws) {
  const ga::PlasticOverlapPath path(ga::PlasticOverlapLaw::unbonded(kKc));
  const std::vector<double> down{2e-6, 1e-6};
  EXPECT_THROW(path.along(down), std::invalid_argument);
  EXPECT_THROW(path.at(-1e-6), std::invalid_argument);
  EXPECT_THROW(ga::PlasticOverlapPath(ga::PlasticOverlapLaw::unbonded(kKc, 1.0)),
               std::invalid_argument);  // f_p(0) = 1: no elastic overlap ever
}
