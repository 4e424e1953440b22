// The rank-sum test, the Hodges-Lehmann shift and Holm's correction against values computed
// by hand from their definitions (Hollander, Wolfe & Chicken, sections 4.1-4.3; Holm 1979).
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

TEST(SignTest, ExactBinomialTailsBothSides) {
  // 10 of 12 above: 2 * (1 + 12 + 66) / 4096 = 158 / 4096 (binomial coefficients by hand).
  EXPECT_NEAR(sign_test_p(10, 2), 158.0 / 4096.0, 1e-15);
  EXPECT_NEAR(sign_test_p(2, 10), 158.0 / 4096.0, 1e-15);
  EXPECT_NEAR(sign_test_p(5, 0), 2.0 / 32.0, 1e-15);  // the smallest p of five pairs
  EXPECT_DOUBLE_EQ(sign_test_p(6, 6), 1.0);
  EXPECT_DOUBLE_EQ(sign_test_p(0, 0), 1.0);
  EXPECT_NEAR(sign_test_p(4, 3), 1.0, 1e-12);  // 2 * 64 / 128, in logs
  // Past 2^-1074: 1200 of 2000, p = 3.505006206935645e-19 in exact integer arithmetic
  // (Python: 2 * sum(comb(2000, i) for i in range(801)) / 2**2000). The logs of lgamma near
  // 1.3e4 lose about 1e-12 relative each, so the product is good to well within 1e-6.
  EXPECT_NEAR(sign_test_p(1200, 800) / 3.505006206935645e-19, 1.0, 1e-6);
  EXPECT_THROW(sign_test_p(-1, 3), std::invalid_argument);
}

TEST(HodgesLehmann, ShiftIsTheMedianDifferenceAndTheIntervalNeedsEnoughRuns) {
  // a - b over {1,2,3} x {4,5,6}: -5, -4, -4, -3, -3, -3, -2, -2, -1; median -3.
  const ShiftEstimate s = hodges_lehmann_shift({1, 2, 3}, {4, 5, 6});
  EXPECT_TRUE(s.exact);
  EXPECT_DOUBLE_EQ(s.estimate, -3.0);
  // P(U = 0) = 1/20 exceeds 0.025, so no interval of 95 % exists with 3 and 3 runs ...
  EXPECT_FALSE(s.interval.has_value());
  // ... but P(U < 1) = 0.05 allows C = 1 at 90 %: the extreme differences.
  const ShiftEstimate t = hodges_lehmann_shift({1, 2, 3}, {4, 5, 6}, 0.90);
  ASSERT_TRUE(t.interval);
  EXPECT_DOUBLE_EQ(t.interval->low, -5.0);
  EXPECT_DOUBLE_EQ(t.interval->high, -1.0);
  // An even count of differences averages the middle two: {0, 1} - {0.5, 10} -> -10, -9,
  // -0.5, 0.5.
  EXPECT_DOUBLE_EQ(hodges_lehmann_shift({0, 1}, {0.5, 10}).estimate, -4.75);
  EXPECT_THROW(hodges_lehmann_shift({}, {1}), std::invalid_argument);
  EXPECT_THROW(hodges_lehmann_shift({1}, {2}, 1.0), std::invalid_argument);
}

TEST(HodgesLehmann, ExactIntervalOfEightAgainstEightMatchesTheTable) {
  // a = 20.5..27.5 (off the integers, so no value ties), b = 10..17: the 64 differences
  // are 10.5 + k, k = i - j, with 8 - |k| of each k. Two-sided 5 %: the tabled lower critical
  // U of 8 and 8 is 13 (P(U <= 13) <= 0.025 < P(U <= 14)), so C = 14. Counting up from
  // k = -7: 1, 3, 6, 10, 15 differences, so D(14) is at k = -3 and D(51) at k = +3.
  std::vector<double> a, b;
  for (int i = 0; i < 8; ++i) {
    a.push_back(20.5 + i);
    b.push_back(10 + i);
  }
  const ShiftEstimate s = hodges_lehmann_shift(a, b);
  ASSERT_TRUE(s.interval);
  EXPECT_TRUE(s.exact);
  EXPECT_DOUBLE_EQ(s.estimate, 10.5);
  EXPECT_DOUBLE_EQ(s.interval->low, 7.5);
  EXPECT_DOUBLE_EQ(s.interval->high, 13.5);
}

TEST(HodgesLehmann, LargeSamplesUseTheNormalApproximationOfC) {
  // 60 against 60 (3600 differences, past the exact limit): C = round(1800 - 1.959964 *
  // sqrt(3600 * 121 / 12)) = round(1426.58) = 1427. The differences 5.25 + k come 60 - |k|
  // of each k = i - j; counting up from k = -59 the first 53 values of k hold 53 * 54 / 2 =
  // 1431 >= 1427 differences (52 values hold 1378), so D(1427) is at k = -59 + 52 = -7.
  std::vector<double> a, b;
  for (int i = 0; i < 60; ++i) {
    a.push_back(5.25 + i);
    b.push_back(i);
  }
  const ShiftEstimate s = hodges_lehmann_shift(a, b);
  ASSERT_TRUE(s.interval);
  EXPECT_FALSE(s.exact);
  EXPECT_DOUBLE_EQ(s.estimate, 5.25);
  EXPECT_DOUBLE_EQ(s.interval->low, 5.25 - 7);
  EXPECT_DOUBLE_EQ(s.interval->high, 5.25 + 7);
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
