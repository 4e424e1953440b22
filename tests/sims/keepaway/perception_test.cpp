#include "sims/keepaway/perception.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sims/keepaway/world.hpp"

namespace testbed::keepaway {
namespace {

TEST(KeepawayPerception, DistancesAreQuantisedAsTheServerDoes) {
  // round_0.1(exp(round_0.1(ln d))): worked by hand.
  EXPECT_DOUBLE_EQ(quantise_distance(0.95), 0.9);   // ln = -0.051 -> -0.1 -> 0.905 -> 0.9
  EXPECT_DOUBLE_EQ(quantise_distance(10.0), 10.0);  // 2.303 -> 2.3 -> 9.974 -> 10.0
  EXPECT_DOUBLE_EQ(quantise_distance(12.0), 12.2);  // 2.485 -> 2.5 -> 12.18 -> 12.2
  // At most about 5 % off (half a log step) plus half of the final 0.1 rounding.
  for (double d = 0.5; d < 30.0; d += 0.137) {
    EXPECT_LE(std::abs(quantise_distance(d) - d), d * (std::exp(0.05) - 1.0) + 0.05 + 1e-12) << d;
  }
}

class PerceptionWorld : public ::testing::Test {
 protected:
  PerceptionWorld() : world_(params_) {
    for (int i = 0; i < world_.num_players(); ++i)
      world_.place_player(i, {-8.0 + 3.0 * i, 2.0 * i - 4.0}, 10.0 * i);
    world_.place_ball({1.0, 1.0}, {0.5, -0.2});
  }
  Params params_;
  World world_;
};

TEST_F(PerceptionWorld, FullPerceptionIsTheTruth) {
  View v;
  true_view(world_, 1, 7, v);
  EXPECT_EQ(v.pos, world_.player(1).pos);
  EXPECT_EQ(v.ball.pos, world_.ball().pos);
  EXPECT_EQ(v.players[3].pos, world_.player(3).pos);
  EXPECT_DOUBLE_EQ(v.confidence(v.ball), 1.0);
}

TEST_F(PerceptionWorld, SeesArriveOnTwoCyclesOutOfThreeAndConfidenceDecays) {
  WorldModel m;
  m.reset(0, 0);
  int sees = 0;
  for (long cycle = 0; cycle < 30; ++cycle) {
    m.sense(world_, cycle, params_);
    if (m.view().ball.time == cycle) ++sees;
    // Never more than one cycle old, so confidence stays at or above 0.99.
    EXPECT_GE(m.view().confidence(m.view().ball), 0.99 - 1e-12) << cycle;
  }
  EXPECT_EQ(sees, 20);
}

TEST_F(PerceptionWorld, BeliefsAreWithinTheQuantisationOfTheTruth) {
  WorldModel m;
  m.reset(0, 0);
  m.sense(world_, 0, params_);
  const View& v = m.view();
  for (int i = 1; i < world_.num_players(); ++i) {
    const double d = world_.player(i).pos.dist(v.pos);
    // Distance error (5 % + 0.05 m) and direction error (0.5 degree) combined.
    const double bound = d * (std::exp(0.05) - 1.0) + 0.05 + d * std::sin(0.5 * kDegToRad) + 1e-9;
    EXPECT_LE(v.players[static_cast<std::size_t>(i)].pos.dist(world_.player(i).pos), bound) << i;
  }
  EXPECT_EQ(v.pos, world_.player(0).pos);  // own state is exact (a documented simplification)
}

TEST_F(PerceptionWorld, OwnKickIsPredictedOnCyclesWithoutASee) {
  // Keeper 0 next to a resting ball; its see phase puts cycle 2 without a see.
  World w(params_);
  for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-8.0 + 3.0 * i, 8.0}, 0.0);
  w.place_player(0, {0.0, 0.0}, 0.0);
  w.place_ball({0.7, 0.0});
  WorldModel m;
  m.reset(0, 0);
  m.sense(w, 1, params_);  // (1 + 0) % 3 = 1: a see
  ASSERT_EQ(m.view().ball.time, 1);
  const Command kick = Command::kick(50.0, 0.0);
  m.act(kick, params_);
  m.sense(w, 2, params_);  // (2 + 0) % 3 = 2: no see, so a prediction with our kick
  EXPECT_EQ(m.view().ball.time, 1);
  EXPECT_GT(m.view().ball.vel.x, 0.5);  // 50 x 0.027 x (efficiency about 0.9)
}

TEST(KeepawayPerceptionRules, ABallAtAnOpponentsFeetIsSeenStanding) {
  // [UvA] calculateStateBall: the see's velocity is dropped when an opponent can kick the
  // ball and we cannot; with the opponent away the see's (quantised) velocity stands.
  const Params params;
  for (const double taker_x : {5.5, 0.0}) {
    World w(params);
    for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-8.0 + 3.0 * i, 8.0}, 0.0);
    w.place_player(0, {0.0, 0.0}, 0.0);
    w.place_player(3, {taker_x, taker_x == 0.0 ? -6.0 : 0.5}, 0.0);  // taker 3
    w.place_ball({5.0, 0.0}, {1.0, 0.0});
    WorldModel m;
    m.reset(0, 0);
    m.sense(w, 0, params);  // a see
    ASSERT_EQ(m.view().ball.time, 0);
    if (taker_x == 5.5) {
      EXPECT_EQ(m.view().ball.vel, Vec2{}) << "taker next to the ball";
    } else {
      EXPECT_NEAR(m.view().ball.vel.x, 1.0, 0.1) << "taker far from the ball";
    }
  }
}

TEST(KeepawayPerceptionRules, RunningIntoTheBallShowsInTheBodySense) {
  // Keeper 0 dashes along +x into a ball rolling towards it; the server bounces both at
  // -0.1 (noiseless world, so the bounce cycle repeats). On the next cycle without a see
  // the world model must not believe the ball still runs through the player.
  const Params params = Params{}.noiseless();
  const auto setup = [](World& w) {
    for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-8.0 + 3.0 * i, 8.0}, 0.0);
    w.place_player(0, {-5.0, 0.0}, 0.0);
    w.place_ball({-2.0, 0.0}, {-0.3, 0.0});
  };
  World probe(params);
  setup(probe);
  Rng rng(0);
  long bounce = -1;
  for (long c = 1; c < 10 && bounce < 0; ++c) {
    probe.dash(0, 100.0);
    probe.step(rng);
    if (probe.ball().vel.x > 0.0) bounce = c;
  }
  ASSERT_GT(bounce, 0);
  World w(params);
  setup(w);
  WorldModel m;
  m.reset(0, static_cast<int>(((2 - bounce) % 3 + 3) % 3));  // no see at cycle `bounce`
  for (long c = 0; c < bounce; ++c) {
    m.sense(w, c, params);
    m.act(Command::dash(100.0), params);
    w.dash(0, 100.0);
    w.step(rng);
  }
  m.sense(w, bounce, params);
  ASSERT_LT(m.view().ball.time, bounce);                            // a prediction, not a see
  EXPECT_GT(m.view().ball.vel.x, 0.0);                              // bounced back, as in the world
  EXPECT_NEAR(m.view().ball.pos.dist(w.player(0).pos), 0.2, 1e-9);  // [UvA] updateBallForCollision
}

}  // namespace
}  // namespace testbed::keepaway
