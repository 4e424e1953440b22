// Linear Sarsa with hashed 1-D tile coding (the keepaway framework learner).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "evolve/sarsa/linear_sarsa.hpp"
#include "evolve/sarsa/sarsa_model.hpp"
#include "sims/keepaway/params.hpp"
#include "sims/keepaway/state_vars.hpp"

namespace testbed::sarsa {
namespace {

std::vector<std::uint32_t> tiles_of(const TileCoder& c, double x, int action = 0) {
  std::vector<std::uint32_t> t(c.tiles_per_action());
  c.tiles(std::vector<double>{x}, action, t.data());
  return t;
}

int differing(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(TileCoder, TilingsAreOffsetByOneThirtySecondOfAWidth) {
  const TileCoder c = TileCoder::one_dimensional({2.0}, 32, 20);
  // One fine cell (2 m / 32) further moves exactly one tiling to its next tile; a whole
  // width moves all of them; inside a fine cell nothing changes.
  EXPECT_EQ(differing(tiles_of(c, 1.0), tiles_of(c, 1.0 + 2.0 / 32)), 1);
  EXPECT_EQ(differing(tiles_of(c, 1.0), tiles_of(c, 3.0)), 32);
  EXPECT_EQ(differing(tiles_of(c, 1.01), tiles_of(c, 1.02)), 0);
  // Negative values tile the same way (no special case at 0).
  EXPECT_EQ(differing(tiles_of(c, -1.0), tiles_of(c, -1.0 + 2.0 / 32)), 1);
  // Actions hash to other weights.
  EXPECT_EQ(differing(tiles_of(c, 1.0, 0), tiles_of(c, 1.0, 1)), 32);
}

TEST(TileCoder, KeepawayWidthsAreTheFrameworks) {
  const keepaway::Params p;  // 3v2
  const std::vector<double> w = keepaway::tile_widths(p);
  ASSERT_EQ(w.size(), 13u);
  const double deg10 = 10.0 * 3.14159265358979323846 / 180.0;
  const std::vector<double> expected{2, 2, 3, 2, 3, 2, 3, 3, 3, 4, 4, deg10, deg10};
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_DOUBLE_EQ(w[i], expected[i]) << i;
}

TEST(LinearSarsa, TheSmdpUpdateUsesTheClockBetweenAnAgentsDecisions) {
  // One variable, one tiling, two actions, alpha 0.5 (the step is alpha / 1 tile).
  Params p;
  p.alpha = 0.5;
  p.tilings = 1;
  p.memory_bits = 10;
  p.epsilon = 0.0;
  const TileCoder coder = TileCoder::one_dimensional({1.0}, 1, 10);
  ValueFunction v;
  SarsaAgents agents(p, coder, 2, 1, &v);
  const std::uint32_t hold = tiles_of(coder, 0.5, 0)[0], pass = tiles_of(coder, 0.5, 1)[0];
  v.weights[0][hold] = 1.0;  // action 0 is greedy
  agents.set_stream(Rng(1));
  agents.begin_decision(0, 0.0);
  EXPECT_EQ(agents.act(std::vector<double>{0.5}), 0);
  // 3 cycles later: delta = 3 + Q(s', 0) - Q(s, 0) = 3 + 1 - 1 = 3, w += 0.5 * 3.
  agents.begin_decision(0, 3.0);
  EXPECT_EQ(agents.act(std::vector<double>{0.5}), 0);
  EXPECT_DOUBLE_EQ(v.weights[0][hold], 2.5);
  // The end, 2 cycles on: delta = 2 - Q(s, 0) = 2 - 2.5, w += 0.5 * -0.5.
  agents.end_episode(5.0);
  EXPECT_DOUBLE_EQ(v.weights[0][hold], 2.25);
  EXPECT_DOUBLE_EQ(v.weights[0][pass], 0.0);
}

TEST(LinearSarsa, IndependentAgentsLearnInTheirOwnWeightsUnlessShared) {
  Params p;
  p.tilings = 4;
  p.memory_bits = 12;
  const TileCoder coder = TileCoder::one_dimensional({1.0}, 4, 12);
  for (bool shared : {false, true}) {
    p.shared = shared;
    ValueFunction v;
    SarsaAgents agents(p, coder, 2, 3, &v);
    ASSERT_EQ(v.weights.size(), shared ? 1u : 3u);
    agents.set_stream(Rng(2));
    agents.begin_decision(1, 0.0);
    agents.act(std::vector<double>{0.3});
    agents.end_episode(7.0);  // only agent 1 acted: only its weights move
    for (std::size_t g = 0; g < v.weights.size(); ++g) {
      const bool moved =
          std::any_of(v.weights[g].begin(), v.weights[g].end(), [](double x) { return x != 0.0; });
      EXPECT_EQ(moved, shared || g == 1) << "group " << g;
    }
  }
}

TEST(SarsaModel, JsonRoundTripKeepsEveryWeightAndRejectsBadIndices) {
  Model m;
  m.params.memory_bits = 8;
  m.num_actions = 3;
  m.num_agents = 2;
  m.coder = std::make_shared<const TileCoder>(
      TileCoder::one_dimensional({2.0, 3.0}, m.params.tilings, 8));
  m.values.weights.assign(2, std::vector<double>(256, 0.0));
  m.values.weights[1][17] = 0.1 + 0.2;
  const Json j = model_to_json(m);
  const Model back = model_from_json(j, 2, 3, "test", "");
  EXPECT_EQ(back.values.weights, m.values.weights);
  EXPECT_EQ(model_to_json(back).dump(), j.dump());
  Json bad = j;
  bad["weights"][1][0][0] = 256;
  EXPECT_THROW(model_from_json(bad, 2, 3, "test", ""), std::exception);
  EXPECT_THROW(model_from_json(j, 1, 3, "test", ""), std::exception);  // tiles read input 1 of 1
}

}  // namespace
}  // namespace testbed::sarsa
