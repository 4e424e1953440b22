// Fitness sharing formulas on hand-computed cases (seed 000 Eq. 1, specs/sbb.md 9.4;
// SBB competitive sharing, 9.2).
#include "evolve/sbb/sharing.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace testbed::sbb {
namespace {

// Host A: one game (10 s, ends at (0, 0)). Host B: (4 s, (0, 0)) and (6 s, far).
// Host C: no games yet.
std::vector<std::vector<Game>> histories(double far) {
  return {{{10.0, {0.0, 0.0}}}, {{4.0, {0.0, 0.0}}, {6.0, {far, far}}}, {}};
}

std::vector<double> share(const std::vector<std::vector<Game>>& h, SharingOptions o = {},
                          int threads = 1) {
  std::vector<std::span<const Game>> spans(h.begin(), h.end());
  return shared_fitness(spans, o, threads);
}

TEST(FitnessSharing, HandComputedCaseWithTheFlooredDenominator) {
  const auto s = share(histories(1.0));
  // A's game: B's nearest game is (4, (0,0)) at distance 0: D = 1 * 4, share 10 / 4.
  EXPECT_DOUBLE_EQ(s[0], 2.5);
  // B's first game: A's game at distance 0: D = 10, share 0.4. B's second game: A's game
  // at distance sqrt((1 + 1) / 2) = 1, weight 0, D = 0 -> floored at 0.1 s: share 60.
  EXPECT_DOUBLE_EQ(s[1], (0.4 + 60.0) / 2.0);
  EXPECT_DOUBLE_EQ(s[2], 0.0);  // no history, no shared fitness
}

TEST(FitnessSharing, RmsAndSquaredDistancesWeighDifferently) {
  // B's second game at (0.5, 0.5): RMS distance 0.5 (weight 0.5), squared 0.25 (0.75).
  const auto rms = share(histories(0.5));
  EXPECT_DOUBLE_EQ(rms[1], (0.4 + 6.0 / (0.5 * 10.0)) / 2.0);
  SharingOptions squared;
  squared.squared_distance = true;
  const auto sq = share(histories(0.5), squared);
  EXPECT_DOUBLE_EQ(sq[1], (0.4 + 6.0 / (0.75 * 10.0)) / 2.0);
}

TEST(FitnessSharing, IncludingSelfBoundsEveryShareByOne) {
  SharingOptions self;
  self.include_self = true;
  const auto s = share(histories(1.0), self);
  EXPECT_DOUBLE_EQ(s[0], 10.0 / (10.0 + 4.0));
  EXPECT_DOUBLE_EQ(s[1], (4.0 / (4.0 + 10.0) + 6.0 / (6.0 + 0.0)) / 2.0);
}

TEST(FitnessSharing, DistancesBeyondOneAreClampedSoWeightsStayNonNegative) {
  std::vector<std::vector<Game>> h{{{10.0, {0.0}}}, {{5.0, {3.0}}}};  // badly scaled: distance 3
  const auto s = share(h);
  EXPECT_DOUBLE_EQ(s[0], 10.0 / 0.1);  // weight clamped to 0, denominator floored
}

TEST(FitnessSharing, TheResultDoesNotDependOnTheThreadCount) {
  Rng rng(5);
  std::vector<std::vector<Game>> h(17);
  for (auto& games : h)
    for (int g = 0; g < 9; ++g)
      games.push_back({rng.uniform(0, 20), {rng.uniform01(), rng.uniform01(), rng.uniform01()}});
  EXPECT_EQ(share(h, {}, 1), share(h, {}, 4));
}

TEST(CompetitiveFitness, EachPointSharesItsRewardAmongTheHostsThatEarnIt) {
  const std::vector<std::vector<double>> g{{1.0, 0.0, 0.0}, {1.0, 1.0, 0.0}};
  const auto s1 = competitive_fitness(g, 1.0);
  EXPECT_DOUBLE_EQ(s1[0], 0.5);        // point 0 shared by two; point 2 solved by nobody
  EXPECT_DOUBLE_EQ(s1[1], 0.5 + 1.0);  // and point 1 alone
  const auto s3 = competitive_fitness(g, 3.0);
  EXPECT_DOUBLE_EQ(s3[0], 0.125);
  EXPECT_DOUBLE_EQ(s3[1], 1.125);
}

}  // namespace
}  // namespace testbed::sbb
