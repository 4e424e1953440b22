#include "sims/acrobot/start_states.hpp"

#include <gtest/gtest.h>

#include <set>

namespace testbed::acrobot {
namespace {

TEST(AcrobotStarts, GeneralisationSetIsFiftyEqualStepsEachSide) {
  const auto s = generalisation_starts();
  ASSERT_EQ(s.size(), 100u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].theta2, 0.0);
    EXPECT_EQ(s[i].dtheta1, 0.0);
    EXPECT_EQ(s[i].dtheta2, 0.0);
    EXPECT_NE(s[i].theta1, 0.0);
    EXPECT_LE(std::abs(s[i].theta1), kPi / 2 + 1e-15);
    EXPECT_DOUBLE_EQ(s[i].theta1, -s[s.size() - 1 - i].theta1);  // symmetric about hanging
    if (i > 0 && i != 50) {
      EXPECT_NEAR(s[i].theta1 - s[i - 1].theta1, kPi / 100, 1e-15);
    }
  }
  EXPECT_NEAR(s.front().theta1, -kPi / 2, 1e-15);
  EXPECT_NEAR(s[50].theta1, kPi / 100, 1e-15);
}

TEST(AcrobotStarts, PointPopulationDrawsTheFullCircleAtRest) {
  Rng rng = Rng::stream(1, {});
  PointPopulation pop(2000, rng);
  int upper_half = 0;
  for (const State& p : pop.points()) {
    EXPECT_GT(p.theta1, -kPi);
    EXPECT_LE(p.theta1, kPi);
    EXPECT_EQ(p.theta2, 0.0);
    EXPECT_EQ(p.dtheta1, 0.0);
    upper_half += std::abs(p.theta1) > kPi / 2 ? 1 : 0;
  }
  // Half the circle has |theta1| > pi/2; binomial sd sqrt(2000/4) = 22; 5 sigma.
  EXPECT_NEAR(upper_half, 1000, 112);
}

TEST(AcrobotStarts, ReplaceChangesExactlyGapDistinctPoints) {
  Rng rng = Rng::stream(2, {});
  PointPopulation pop(60, rng);
  const auto before = pop.points();
  const std::vector<int> replaced = pop.replace(10, rng);
  ASSERT_EQ(replaced.size(), 10u);
  EXPECT_EQ(std::set<int>(replaced.begin(), replaced.end()).size(), 10u);
  EXPECT_TRUE(std::is_sorted(replaced.begin(), replaced.end()));
  const std::set<int> r(replaced.begin(), replaced.end());
  for (int i = 0; i < 60; ++i) {
    if (r.count(i) == 0) {
      EXPECT_EQ(pop.points()[i].theta1, before[i].theta1);
    } else {
      EXPECT_NE(pop.points()[i].theta1, before[i].theta1);
    }
  }
}

TEST(AcrobotStarts, ReplacementChoosesUniformly) {
  // Every index is equally likely to be replaced: 10 of 60 per round, 6000 rounds, so
  // each index expects 1000 with binomial sd sqrt(6000 * 1/6 * 5/6) = 28.9; 5 sigma.
  Rng rng = Rng::stream(3, {});
  PointPopulation pop(60, rng);
  std::vector<int> hits(60, 0);
  for (int round = 0; round < 6000; ++round) {
    for (int i : pop.replace(10, rng)) ++hits[i];
  }
  for (int h : hits) EXPECT_NEAR(h, 1000, 5 * 28.9);
}

TEST(AcrobotStarts, SameStreamSamePopulation) {
  Rng a = Rng::stream(9, {1}), b = Rng::stream(9, {1});
  PointPopulation pa(60, a), pb(60, b);
  pa.replace(10, a);
  pb.replace(10, b);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(pa.points()[i].theta1, pb.points()[i].theta1);
}

TEST(AcrobotStarts, BadSizesThrow) {
  Rng rng(0);
  EXPECT_THROW(PointPopulation(-1, rng), std::invalid_argument);
  PointPopulation p(5, rng);
  EXPECT_THROW(p.replace(6, rng), std::invalid_argument);
}

// Seed 001's ablation trains on hanging alone: an empty population, nothing to replace.
TEST(AcrobotStarts, AnEmptyPopulationIsAllowedAndReplacesNothing) {
  Rng rng(0);
  PointPopulation p(0, rng);
  EXPECT_TRUE(p.points().empty());
  EXPECT_TRUE(p.replace(0, rng).empty());
  EXPECT_THROW(p.replace(1, rng), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::acrobot
