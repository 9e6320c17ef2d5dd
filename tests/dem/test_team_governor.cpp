// The team governor (dem/engine/team_governor.hpp): measured step times choose the team.
#include <gtest/gtest.h>

#include <functional>

#include "dem/engine/team_governor.hpp"

using grainwave::dem::TeamGovernor;

namespace {

// Runs `steps` typical steps whose wall time is step_seconds(team); returns the steps each team
// size took, indexed by team.
std::vector<long> drive(TeamGovernor& g, int requested, long steps,
                        const std::function<double(int)>& step_seconds) {
  std::vector<long> steps_at(requested + 1, 0);
  for (long s = 0; s < steps; ++s) {
    const int team = g.team(requested);
    ++steps_at[team];
    g.record(step_seconds(team), true);
  }
  return steps_at;
}

}  // namespace

TEST(TeamGovernor, OneThreadAskedIsOneThreadAlways) {
  TeamGovernor g;
  const auto at = drive(g, 1, 10000, [](int) { return 1e-3; });
  EXPECT_EQ(at[1], 10000);
  EXPECT_EQ(g.trials(), 0);
}

// Another process busy on a core: 2 threads step slower than 1. The governor moves to 1 within
// its first trial and stays (its later trials of 2 lose).
TEST(TeamGovernor, BusyMachineMovesToTheFasterSmallerTeam) {
  TeamGovernor g;
  const auto at = drive(g, 2, 20000, [](int team) { return team == 2 ? 1.2e-3 : 1.0e-3; });
  EXPECT_EQ(g.current(), 1);
  EXPECT_EQ(g.moves(), 1);
  EXPECT_GE(g.trials(), 3);
  // The first window (20 ms = 20 steps) and first trial come after 8 settling steps; later the
  // slower team runs only in the trial windows, ever rarer.
  EXPECT_LT(at[2], 0.02 * 20000) << at[2];
}

// An idle machine: the whole team is faster, the trials of a smaller team lose and become rare.
TEST(TeamGovernor, IdleMachineKeepsTheWholeTeamAndTrialsBecomeRare) {
  TeamGovernor g;
  const auto at = drive(g, 2, 200000, [](int team) { return team == 2 ? 0.7e-3 : 1.0e-3; });
  EXPECT_EQ(g.current(), 2);
  EXPECT_EQ(g.moves(), 0);
  EXPECT_LT(at[1], 0.01 * 200000) << at[1];
}

// A difference within the scatter of two windows (3 %) does not move the team.
TEST(TeamGovernor, ASmallDifferenceDoesNotMoveTheTeam) {
  TeamGovernor g;
  drive(g, 2, 50000, [](int team) { return team == 2 ? 1.0e-3 : 0.97e-3; });
  EXPECT_EQ(g.current(), 2);
  EXPECT_EQ(g.moves(), 0);
}

// The neighbour goes away: the governor goes back to the whole team within its longest gap
// (128 windows of 20 steps) and a trial.
TEST(TeamGovernor, ReturnsToTheWholeTeamWhenTheMachineIsFreeAgain) {
  TeamGovernor g;
  drive(g, 2, 20000, [](int team) { return team == 2 ? 1.2e-3 : 1.0e-3; });
  ASSERT_EQ(g.current(), 1);
  drive(g, 2, 128 * 20 + 4 * 20, [](int team) { return team == 2 ? 0.7e-3 : 1.0e-3; });
  EXPECT_EQ(g.current(), 2);
}

// Steps that do extra work (time-step re-estimates) do not enter the means: a slow atypical step
// at the whole team does not make the smaller team look faster.
TEST(TeamGovernor, AtypicalStepsAreLeftOut) {
  TeamGovernor g;
  for (long s = 0; s < 50000; ++s) {
    const int team = g.team(2);
    const bool typical = s % 10 != 0;
    const double seconds = team == 2 ? (typical ? 0.7e-3 : 50e-3) : 1.0e-3;
    g.record(seconds, typical);
  }
  EXPECT_EQ(g.current(), 2);
  EXPECT_EQ(g.moves(), 0);
}

// Four threads asked for, two cores' worth available: 4 → 2, and trials of 1 and of 4 both lose.
TEST(TeamGovernor, LargerTeamsStepDownAndTryBothWays) {
  TeamGovernor g;
  auto seconds = [](int team) { return team == 4 ? 1.5e-3 : team == 2 ? 0.6e-3 : 1.0e-3; };
  const auto at = drive(g, 4, 100000, seconds);
  EXPECT_EQ(g.current(), 2);
  EXPECT_EQ(g.moves(), 1);
  EXPECT_GT(at[1], 0);  // tried
  EXPECT_GT(at[4], 0);
  EXPECT_GT(at[2], 0.97 * 100000);
}

TEST(TeamGovernor, OffMeansTheTeamAskedFor) {
  TeamGovernor g;
  g.set_adaptive(false);
  const auto at = drive(g, 2, 10000, [](int team) { return team == 2 ? 2e-3 : 1e-3; });
  EXPECT_EQ(at[2], 10000);
  EXPECT_EQ(g.trials(), 0);
}
