#include "sims/keepaway/state_vars.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace testbed::keepaway {
namespace {

View hand_built() {
  // K1 = keeper 0 at (0, 0); K at (4, 0) and (0, -6); takers at (1, 1) and (4, 3).
  View v;
  v.self = 0;
  const Vec2 pos[] = {{0, 0}, {4, 0}, {0, -6}, {1, 1}, {4, 3}};
  for (int i = 0; i < 5; ++i) v.players[static_cast<std::size_t>(i)].pos = pos[i];
  v.pos = pos[0];
  return v;
}

TEST(KeepawayStateVars, FrameworkOrderOnHandBuiltPositions) {
  const Params p;
  const View v = hand_built();
  std::array<double, 13> s{};
  keeper_state(v, p, s);
  const double r2 = std::sqrt(2.0);
  const double expected[13] = {
      0.0,                    // dist(K1, C)
      4.0, 6.0,               // dist(K1, K2), dist(K1, K3): sorted by distance
      r2, 5.0,                // dist(K1, T1), dist(K1, T2)
      4.0, 6.0,               // dist(K2, C), dist(K3, C)
      r2, 5.0,                // dist(T1, C), dist(T2, C)
      3.0, std::hypot(1, 7),  // min_j dist(K2, Tj) = to (4, 3); min_j dist(K3, Tj) = to (1, 1)
      // min_j ang(K2, K1, Tj): (4, 0) vs (1, 1) is 45 deg, vs (4, 3) is 36.87 deg.
      std::atan2(3.0, 4.0),
      // ang(K3, K1, Tj): (0, -6) vs (1, 1) is 135 deg, vs (4, 3) is 126.87 deg.
      std::acos((0 * 4 + -6 * 3) / (6.0 * 5.0)),
  };
  for (int i = 0; i < 13; ++i) EXPECT_NEAR(s[i], expected[i], 1e-12) << "variable " << i + 1;
}

TEST(KeepawayStateVars, CountsAndLayout) {
  for (auto [k, t, n] : {std::tuple{3, 2, 13}, std::tuple{4, 3, 19}, std::tuple{5, 4, 25}}) {
    Params p;
    p.keepers = k;
    p.takers = t;
    EXPECT_EQ(p.num_state_vars(), n);
    const StateLayout at(p);
    EXPECT_EQ(at.teammate_min_taker_angle + k - 1, n);
  }
}

TEST(KeepawayStateVars, EndStateIsKeeperOnly) {
  const Params p;
  const View v = hand_built();
  std::array<double, 5> e{};
  end_state(v, p, e);
  EXPECT_DOUBLE_EQ(e[0], 0.0);
  EXPECT_DOUBLE_EQ(e[1], 4.0);
  EXPECT_DOUBLE_EQ(e[2], 6.0);
  EXPECT_DOUBLE_EQ(e[3], 4.0);
  EXPECT_DOUBLE_EQ(e[4], 6.0);
}

}  // namespace
}  // namespace testbed::keepaway
