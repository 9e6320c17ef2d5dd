// Cross-check 1: the DEM's incremental Li–Fjær law against the exact (CVODE / closed-form)
// reference of the same equations, through the loops of the paper's Fig 6 and shear loops.
#include <gtest/gtest.h>

#include <set>

#include "verification/contact_law_check.hpp"

namespace gv = grainwave::verification;
using Law = grainwave::dem::LiFjaerLaw;

TEST(ContactLawCheck, Fig6LoopsMatchTheExactReference) {
  const Law::Params p;  // Table 1 and docs/theory.md defaults
  const auto loops = gv::standard_contact_loops(p, 0.5e-3, 2000);
  ASSERT_EQ(loops.size(), 4u);
  for (const auto& loop : loops) {
    SCOPED_TRACE(loop.name);
    EXPECT_GT(loop.force_scale, 0.5);  // the loops load the contact by newtons
    EXPECT_LT(loop.max_relative_force_error, 2e-3);
    EXPECT_LE(loop.state_mismatches, 2);  // a discrete failure may fall one step apart
  }
  // The first loop visits bonded, broken and (after separation) unbonded, in that order.
  std::vector<int> order;
  for (const auto& s : loops[0].samples) {
    if (order.empty() || order.back() != s.state) order.push_back(s.state);
  }
  EXPECT_EQ(order, (std::vector<int>{1, 2, 0})) << "states bonded(1) -> broken(2) -> unbonded(0)";
  // The bonded shear loop fails in shear and ends broken.
  EXPECT_EQ(loops[3].samples.back().state, 2);
}

TEST(ContactLawCheck, ErrorFallsAtLeastLinearlyWithTheStep) {
  const Law::Params p;
  const auto coarse = gv::standard_contact_loops(p, 0.5e-3, 250);
  const auto fine = gv::standard_contact_loops(p, 0.5e-3, 1000);
  // The plastic loops (normal): the explicit plastic update is first order in the increment.
  for (int i : {0, 1}) {
    SCOPED_TRACE(coarse[i].name);
    EXPECT_LT(fine[i].max_relative_force_error, 0.35 * coarse[i].max_relative_force_error);
  }
}

TEST(ContactLawCheck, FrozenPlasticityGivesClosedElasticLoops) {
  Law::Params p;
  p.freeze_plasticity = true;
  const auto loop = gv::run_normal_loop("frozen", p, Law::State::bonded, 0.5e-3,
                                        {5e-6, 6.5e-6, 5e-6, 6.5e-6, 5e-6}, 400);
  EXPECT_LT(loop.max_relative_force_error, 1e-12);
  EXPECT_DOUBLE_EQ(loop.samples.back().plastic_overlap, 5e-6);  // no ratcheting of u_n,p
  EXPECT_NEAR(loop.samples.back().force, 0.0, 1e-9);
}
