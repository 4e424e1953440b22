#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace testbed {
namespace {

TEST(Rng, SameKeySameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Rng, SeedingIsSplitMix64) {
  // The first SplitMix64 output for state 0 is the published 0xE220A8397B1DCDAF
  // (Steele, Lea & Flood 2014; Vigna's splitmix64.c); Rng(0) takes it as its first word.
  EXPECT_EQ(Rng(0).state()[0], 0xE220A8397B1DCDAFull);
}

TEST(Rng, RegressionPins) {
  // Produced by this implementation when it was written. Every run's results depend on
  // these streams, so a change here must be deliberate (and noted as breaking
  // reproducibility of earlier runs).
  Rng r(0);
  EXPECT_EQ(r.next(), 0x99EC5F36CB75F2B4ull);
  EXPECT_EQ(r.next(), 0xBF6E1F784956452Aull);
  EXPECT_EQ(r.next(), 0x1A5F849D4933E6E0ull);
  Rng q = Rng::stream(1, {2, 3});
  EXPECT_EQ(q.next(), 0x6EC63B416FD1A062ull);
  EXPECT_EQ(Rng(7).uniform01(), 0.7005764821796896);
}

TEST(Rng, StreamKeysSeparateIdsAndPrefixes) {
  std::set<std::uint64_t> keys;
  // Seeds and ids swapped must differ too: (seed 0, id 1) vs (seed 1, id 0).
  for (std::uint64_t seed : {0ull, 1ull}) {
    keys.insert(stream_key(seed, {}));
    keys.insert(stream_key(seed, {0}));
    keys.insert(stream_key(seed, {0, 0}));
    keys.insert(stream_key(seed, {1}));
    keys.insert(stream_key(seed, {0, 1}));
    keys.insert(stream_key(seed, {1, 0}));
  }
  EXPECT_EQ(keys.size(), 12u);
  // A denser sweep: no collisions among 64 seeds x 64 x 64 two-id keys.
  std::set<std::uint64_t> many;
  for (std::uint64_t s = 0; s < 64; ++s) {
    for (std::uint64_t a = 0; a < 64; ++a) {
      for (std::uint64_t b = 0; b < 64; ++b) many.insert(stream_key(s, {a, b}));
    }
  }
  EXPECT_EQ(many.size(), 64u * 64u * 64u);
}

TEST(Rng, StateRoundTrip) {
  Rng a = Rng::stream(7, {1, 2, 3});
  for (int i = 0; i < 10; ++i) a.next();
  Rng b = Rng::from_state(a.state());
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Rng, Uniform01InRangeWithRightMean) {
  Rng r(3);
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Standard error of the mean of U(0,1) is sqrt(1/12/n) = 6.5e-4; 5 sigma.
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12.0 / n));
}

TEST(Rng, BelowIsUniform) {
  Rng r(4);
  const int k = 7, n = 70000;
  std::vector<int> counts(k, 0);
  for (int i = 0; i < n; ++i) {
    const auto v = r.below(k);
    ASSERT_LT(v, static_cast<std::uint64_t>(k));
    ++counts[v];
  }
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - n / k) * (c - n / k) / static_cast<double>(n / k);
  // Chi-square with 6 degrees of freedom: P(chi2 > 22.46) = 0.001.
  EXPECT_LT(chi2, 22.46);
}

TEST(Rng, NormalMoments) {
  Rng r(5);
  const int n = 200000;
  double sum = 0.0, sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sq += x * x;
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  // 5 standard errors: mean sd 1/sqrt(n) = 2.2e-3; variance sd sqrt(2/n) = 3.2e-3.
  EXPECT_NEAR(mean, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 5 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace testbed
