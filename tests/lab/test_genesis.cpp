// Specimen genesis (docs/theory.md §1.5, §2.3, §6.5): geometry, porosity, bonding at zero force,
// floater reduction, steps by phase, the cache description, determinism from the seed.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <numbers>

#include "lab/genesis.hpp"

using namespace grainwave::dem;
using namespace grainwave::lab;

namespace {

// A small specimen: in a box only ~4 diameters wide the wall layers loosen the packing (a
// frictionless 120-sphere packing ends near φ ≈ 0.47, against ≈ 0.36 in bulk), so the target here
// is above that, and friction tuning (packing friction lowered from 0.5 until φ ≤ target + band)
// has to bring the porosity down to it.
GenesisParams small(std::uint64_t seed) {
  GenesisParams p;
  p.count = 120;
  p.porosity = 0.485;
  p.friction = 0.5;
  p.tune_friction = true;
  p.seed = seed;
  p.threads = 1;
  p.floater_iterations = 1;
  p.unbalanced_force_ratio = 2e-2;
  return p;
}

const Specimen& specimen_a() {
  static const Specimen s = generate_specimen(small(7));
  return s;
}

}  // namespace

TEST(Genesis, SpecimenSizeFollowsFromCountAndPorosity) {
  // docs/theory.md §2.3: 4509 spheres, radii 0.40–0.60 mm, φ = 0.39 → 12.6 × 12.6 × 25.3 mm.
  const Vec3 size = specimen_size(4509, 0.40e-3, 0.60e-3, 0.39, 2.0);
  EXPECT_NEAR(size[0], 12.6e-3, 0.05e-3);
  EXPECT_NEAR(size[2], 25.3e-3, 0.1e-3);
  EXPECT_DOUBLE_EQ(size[2], 2.0 * size[0]);
  // The defining relation N (4/3)π⟨r³⟩ = (1 − φ) V, with ⟨r³⟩ = (b⁴ − a⁴)/(4(b − a)).
  const double mean_r3 = (std::pow(0.6e-3, 4) - std::pow(0.4e-3, 4)) / (4 * 0.2e-3);
  EXPECT_NEAR(4509 * 4.0 / 3.0 * std::numbers::pi * mean_r3, 0.61 * size.prod(), 1e-15);
}

TEST(Genesis, RejectsBadParameters) {
  GenesisParams p = small(1);
  p.radius_min = 0.7e-3;  // > radius_max
  EXPECT_THROW(generate_specimen(p), std::invalid_argument);
  p = small(1);
  p.radius_min = -1e-3;
  EXPECT_THROW(generate_specimen(p), std::invalid_argument);
  p = small(1);
  p.porosity = 1.2;
  EXPECT_THROW(generate_specimen(p), std::invalid_argument);
  p = small(1);
  p.timestep_scale = 0.5;
  EXPECT_THROW(generate_specimen(p), std::invalid_argument);
  p = small(1);
  p.compaction_stress = -1.0;
  EXPECT_THROW(generate_specimen(p), std::invalid_argument);
}

TEST(Genesis, ReachesTargetPorosityAndIsotropicStress) {
  const Specimen& s = specimen_a();
  ASSERT_EQ(s.radius.size(), 120u);
  EXPECT_NEAR(s.stats.porosity, 0.485, 0.01);
  EXPECT_LT(s.stats.friction_used, 0.5);  // the tuning acted
  EXPECT_NEAR(s.stats.porosity, porosity(s.radius, s.box), 1e-12);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.stats.wall_stress[a], 0.1e6, 0.01 * 0.1e6);
  // The Love–Weber stress of the packing agrees with the plates (within the wall-layer error).
  EXPECT_NEAR(s.stats.locked_in_stress, 0.1e6, 0.1 * 0.1e6);
  EXPECT_LT(s.stats.unbalanced_force_ratio, 2e-2);
  EXPECT_GT(s.stats.coordination, 2.5);  // pairs only; wall contacts not counted
  // Radii stay in [r_min, r_max] up to the floater growth (one iteration of at most 10 %).
  for (double r : s.radius) {
    EXPECT_GE(r, 0.40e-3);
    EXPECT_LE(r, 0.60e-3 * 1.10 + 1e-15);
  }
}

// On the default recipe (frictionless, jammed and unloaded). On the small frictional specimen of
// specimen_a() the count is not monotone (re-equilibration can make new floaters: a round-off
// change of the engine turned 11 → 9 into 11 → 15), so it is not asserted there.
TEST(Genesis, FloaterReductionLeavesFewerFloaters) {
  GenesisParams p;
  p.count = 200;
  p.porosity = 0.45;
  p.seed = 7;
  p.threads = 1;
  p.floater_iterations = 1;  // so that the grown spheres are the floaters counted before
  const Specimen s = generate_specimen(p);
  std::printf("floaters %d -> %d\n", s.stats.floaters_before_reduction, s.stats.floaters);
  ASSERT_GT(s.stats.floaters_before_reduction, 0);
  EXPECT_LT(s.stats.floaters, s.stats.floaters_before_reduction);
  // Only floaters grow, each by at most floater_growth: the other radii are the drawn ones.
  GenesisParams none = p;
  none.floater_iterations = 0;
  const Specimen plain = generate_specimen(none);
  EXPECT_EQ(plain.stats.floaters, plain.stats.floaters_before_reduction);
  int grown = 0;
  for (std::size_t i = 0; i < s.radius.size(); ++i) {
    EXPECT_GE(s.radius[i], plain.radius[i]);
    EXPECT_LE(s.radius[i], plain.radius[i] * 1.10 * (1 + 1e-15));
    grown += s.radius[i] > plain.radius[i];
  }
  EXPECT_GT(grown, 0);
  EXPECT_LE(grown, s.stats.floaters_before_reduction);
}

TEST(Genesis, StepsAreCountedByPhase) {
  const Specimen& s = specimen_a();
  const GenesisStats& st = s.stats;
  EXPECT_EQ(st.expansion_steps, 8 * 1000);  // expansion_stages × 1000
  EXPECT_EQ(st.compaction_steps, 0);        // a frictional packing is not compacted first
  EXPECT_GT(st.isotropic_stress_steps, 0);
  EXPECT_GT(st.friction_tuning_steps, 0);
  EXPECT_GT(st.floater_steps, 0);
  EXPECT_EQ(st.steps, st.expansion_steps + st.compaction_steps + st.isotropic_stress_steps +
                          st.friction_tuning_steps + st.floater_steps);
}

TEST(Genesis, FrictionlessPackingIsJammedFirstThenUnloadedToTheIsotropicStress) {
  // The frictionless 120-sphere packing (porosity ≈ 0.47 in this small box): jammed at 3 MPa,
  // then at σ_0 in equilibrium; the literal recipe (σ_0 alone, true masses) stops earlier on its
  // slow creep towards jamming, so it is a little looser, not a different packing.
  GenesisParams p = small(7);
  p.friction = 0.0;
  p.tune_friction = false;
  p.porosity = 0.47;
  p.floater_iterations = 0;
  const Specimen fast = generate_specimen(p);
  EXPECT_GT(fast.stats.compaction_steps, 0);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(fast.stats.wall_stress[a], 0.1e6, 0.01 * 0.1e6);
  EXPECT_LT(fast.stats.unbalanced_force_ratio, 2e-2);
  EXPECT_NEAR(fast.stats.porosity, 0.47, 0.01);
  GenesisParams literal = p;
  literal.compaction_stress = 0.0;
  literal.timestep_scale = 1.0;
  const Specimen slow = generate_specimen(literal);
  EXPECT_EQ(slow.stats.compaction_steps, 0);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(slow.stats.wall_stress[a], 0.1e6, 0.01 * 0.1e6);
  EXPECT_LT(slow.stats.unbalanced_force_ratio, 2e-2);
  EXPECT_GE(slow.stats.porosity, fast.stats.porosity);
  EXPECT_NEAR(slow.stats.porosity, fast.stats.porosity, 0.01);
  EXPECT_LT(fast.stats.steps, slow.stats.steps);
}

TEST(Genesis, DescriptionCarriesVersionAndEveryParameter) {
  const GenesisParams p = small(7);
  const std::string d = genesis_description(p);
  EXPECT_EQ(d.rfind("genesis-v2 ", 0), 0u) << d;
  EXPECT_EQ(genesis_description(small(7)), d);
  auto differs = [&](auto change) {
    GenesisParams q = p;
    change(q);
    return genesis_description(q) != d;
  };
  EXPECT_TRUE(differs([](GenesisParams& q) { q.seed = 8; }));
  EXPECT_TRUE(differs([](GenesisParams& q) { q.compaction_stress = 1e6; }));
  EXPECT_TRUE(differs([](GenesisParams& q) { q.timestep_scale = 1.0; }));
  EXPECT_TRUE(differs([](GenesisParams& q) { q.floater_growth = 0.05; }));
  EXPECT_TRUE(differs([](GenesisParams& q) { q.unbalanced_force_ratio = 0.03; }));
  EXPECT_TRUE(differs([](GenesisParams& q) { q.local_damping = 0.8; }));
  // Threads and the progress callback do not change the specimen.
  EXPECT_FALSE(differs([](GenesisParams& q) { q.threads = 2; }));
}

TEST(Genesis, BondsEveryTouchingPairAtZeroForce) {
  const Specimen& s = specimen_a();
  int bonds = 0;
  const double tolerance = 1e-6 * 0.40e-3;
  Simulation sim = make_bonded_simulation(s, LawChoice<LiFjaerLaw>{}, LawChoice<HertzMindlinLaw>{},
                                          tolerance, &bonds);
  // Every pair with gap <= tolerance, counted independently of the engine.
  int touching = 0;
  for (std::size_t i = 0; i < s.radius.size(); ++i)
    for (std::size_t j = i + 1; j < s.radius.size(); ++j)
      if ((s.position[j] - s.position[i]).norm() - s.radius[i] - s.radius[j] <= tolerance)
        ++touching;
  EXPECT_GT(touching, 100);
  EXPECT_EQ(bonds, touching);
  sim.evaluate_forces();
  const auto contacts = sim.contacts();
  int pair_contacts = 0;
  for (const ContactInfo& c : contacts) {
    EXPECT_EQ(c.force_on_j.norm(), 0.0) << "contact " << c.id_i << "-" << c.id_j;
    if (c.id_j >= 0) ++pair_contacts;
  }
  EXPECT_EQ(pair_contacts, touching);
  for (int w = 0; w < kWallCount; ++w) EXPECT_EQ(sim.wall_stress(static_cast<Wall>(w)), 0.0);
  // Bonded state, u_n,p = u_n.
  const auto& histories = std::get<HistoryArray<LiFjaerLaw>>(sim.state().pair_history).history;
  int bonded = 0;
  for (std::size_t k = 0; k < histories.size(); ++k)
    if (sim.state().pair_active[k]) {
      EXPECT_EQ(histories[k].state, LiFjaerLaw::State::bonded);
      EXPECT_EQ(histories[k].plastic_overlap, sim.state().pair_overlap[k]);
      ++bonded;
    }
  EXPECT_EQ(bonded, touching);
}

TEST(Genesis, SameSeedSameSpecimenDifferentSeedDifferent) {
  const Specimen& a = specimen_a();
  const Specimen again = generate_specimen(small(7));
  ASSERT_EQ(again.radius.size(), a.radius.size());
  for (std::size_t i = 0; i < a.radius.size(); ++i) {
    EXPECT_EQ(again.radius[i], a.radius[i]);
    EXPECT_EQ(again.position[i], a.position[i]);
  }
  EXPECT_EQ(again.stats.porosity, a.stats.porosity);
  GenesisParams other = small(8);
  other.floater_iterations = 0;
  other.unbalanced_force_ratio = 5e-2;
  const Specimen b = generate_specimen(other);
  int same = 0;
  for (std::size_t i = 0; i < a.radius.size(); ++i) same += b.radius[i] == a.radius[i];
  EXPECT_EQ(same, 0);
  EXPECT_GT((b.position[0] - a.position[0]).norm(), 1e-6);
}
