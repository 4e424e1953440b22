// The rank-sum test and Holm's correction against values computed by hand from their
// definitions (Hollander, Wolfe & Chicken, section 4.1; Holm 1979).
#include "core/rank_sum.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace testbed {
namespace {

TEST(RankSum, CompletelySeparatedSamplesOfThreeGiveTheSmallestExactP) {
  // U = 0 is 1 of C(6, 3) = 20 equally likely arrangements; two-sided p = 2/20.
  const RankSumResult r = wilcoxon_rank_sum({1, 2, 3}, {4, 5, 6});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.w, 6.0);
  EXPECT_DOUBLE_EQ(r.u, 0.0);
  EXPECT_DOUBLE_EQ(r.p, 0.1);
  // Swapping the samples mirrors U and keeps p.
  const RankSumResult s = wilcoxon_rank_sum({4, 5, 6}, {1, 2, 3});
  EXPECT_DOUBLE_EQ(s.u, 9.0);
  EXPECT_DOUBLE_EQ(s.p, 0.1);
}

TEST(RankSum, ExactTailCountsArrangements) {
  // a = {1, 3}, b = {2, 4, 5}: U = 1 (3 > 2). Of C(5, 2) = 10 arrangements, U <= 1 in 2
  // (U = 0: {1,2}; U = 1: {1,3}), so p = 2 * 2/10.
  const RankSumResult r = wilcoxon_rank_sum({1, 3}, {2, 4, 5});
  EXPECT_DOUBLE_EQ(r.u, 1.0);
  EXPECT_NEAR(r.p, 0.4, 1e-12);
}

TEST(RankSum, TiesUseMidranksAndTheCorrectedNormalApproximation) {
  // Pooled sorted: 1 2 2 3 | ranks 1, 2.5, 2.5, 4. a = {1, 2}: W = 3.5, U = 0.5.
  // mean U = 2, var = 2*2/12 * (5 - (8 - 2)/(4*3)) = 1/3 * 4.5 = 1.5.
  // z = -(|0.5 - 2| - 0.5)/sqrt(1.5) = -0.81650; p = erfc(0.81650/sqrt 2).
  const RankSumResult r = wilcoxon_rank_sum({1, 2}, {2, 3});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.w, 3.5);
  EXPECT_NEAR(r.z, -1.0 / std::sqrt(1.5), 1e-12);
  EXPECT_NEAR(r.p, std::erfc(1.0 / std::sqrt(1.5) / std::sqrt(2.0)), 1e-12);
}

TEST(RankSum, IdenticalSamplesShowNoDifference) {
  EXPECT_DOUBLE_EQ(wilcoxon_rank_sum({2, 2, 2}, {2, 2}).p, 1.0);
  EXPECT_DOUBLE_EQ(wilcoxon_rank_sum({1, 2, 3, 4}, {1, 2, 3, 4}).p, 1.0);
}

TEST(Holm, StepDownAdjustmentIsMonotoneAndCapped) {
  // Sorted 0.01, 0.03, 0.04 times 3, 2, 1: 0.03, 0.06, 0.04 -> running max 0.06.
  const std::vector<double> p = holm_adjust({0.01, 0.04, 0.03});
  EXPECT_NEAR(p[0], 0.03, 1e-15);
  EXPECT_NEAR(p[1], 0.06, 1e-15);
  EXPECT_NEAR(p[2], 0.06, 1e-15);
  EXPECT_DOUBLE_EQ(holm_adjust({0.6, 0.7})[0], 1.0);
}

}  // namespace
}  // namespace testbed
