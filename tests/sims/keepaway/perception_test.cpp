#include "sims/keepaway/perception.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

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
  m.reset(0, SeeSchedule{}, Rng(1));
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
  m.reset(0, SeeSchedule{}, Rng(1));
  m.sense(world_, 0, params_);
  const View& v = m.view();
  for (int i = 1; i < world_.num_players(); ++i) {
    const double d = world_.player(i).pos.dist(v.pos);
    // Distance error (5 % + 0.05 m) and direction error (0.5 degree) combined.
    const double bound = d * (std::exp(0.05) - 1.0) + 0.05 + d * std::sin(0.5 * kDegToRad) + 1e-9;
    EXPECT_LE(v.players[static_cast<std::size_t>(i)].pos.dist(world_.player(i).pos), bound) << i;
  }
  EXPECT_EQ(v.pos, world_.player(0).pos);  // a see places us exactly (a documented simplification)
}

TEST_F(PerceptionWorld, BetweenSeesWeKnowOurPlaceFromTheBodySense) {
  // Keeper 0 runs with the server's movement noise; on the cycles without a see its
  // position is the last one moved on by the sensed velocity, which the body sense gives to
  // 0.01 m/cycle and the degree ([RS] BodySenderPlayerV6): within that of the truth, but
  // not the truth. (Running into a player it would believe its commands instead, as [UvA]
  // does when the body sense shows a collision.)
  WorldModel m;
  m.reset(0, SeeSchedule{}, Rng(1));          // sees on cycles 0 and 1 of every 3
  world_.place_player(0, {-8.0, -9.0}, 0.0);  // along y = -9, where nobody is in the way
  Rng rng(5);
  const double decay = params_.server.player_decay;
  int inexact = 0;
  for (long c = 0; c < 30; ++c) {
    m.sense(world_, c, params_);
    const Player& me = world_.player(0);
    const View& v = m.view();
    if (c % 3 != 2) {
      EXPECT_EQ(v.pos, me.pos) << c;  // a see
    } else {
      // The last see was exact, so the error is one cycle's quantisation of speed (half of
      // 0.01) and direction (half a degree), over player_decay.
      const double speed = me.vel.norm();
      EXPECT_LE(v.pos.dist(me.pos), (0.005 + speed * std::sin(0.5 * kDegToRad)) / decay + 1e-6)
          << c;
      EXPECT_NEAR(v.vel.norm(), speed, 0.005 + 1e-9) << c;
      inexact += v.pos != me.pos;
    }
    m.act(Command::dash(100.0), params_);
    world_.dash(0, 100.0);
    world_.step(rng);
  }
  EXPECT_GT(inexact, 5);  // of the 10 cycles without a see
}

TEST_F(PerceptionWorld, OwnKickIsPredictedOnCyclesWithoutASee) {
  // Keeper 0 next to a resting ball; its see phase puts cycle 2 without a see.
  World w(params_);
  for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-8.0 + 3.0 * i, 8.0}, 0.0);
  w.place_player(0, {0.0, 0.0}, 0.0);
  w.place_ball({0.7, 0.0});
  WorldModel m;
  m.reset(0, SeeSchedule{}, Rng(1));
  m.sense(w, 1, params_);  // (1 + 0) % 3 = 1: a see
  ASSERT_EQ(m.view().ball.time, 1);
  const Command kick = Command::kick(50.0, 0.0);
  m.act(kick, params_);
  m.sense(w, 2, params_);  // (2 + 0) % 3 = 2: no see, so a prediction with our kick
  EXPECT_EQ(m.view().ball.time, 1);
  EXPECT_GT(m.view().ball.vel.x, 0.5);  // 50 x 0.027 x (efficiency about 0.9)
}

TEST(KeepawayPerceptionRules, SeesFollowTheSynchTimer) {
  // [RS] SyncTimer with synch_offset 80, a player's view timer started at a think. At
  // normal width (4 ticks, 150 ms) the think at 80 ms gives sees at 230 and 80 ms (none
  // in the window's cycle 1), 180 ms at 300 and 150 (none in cycle 2), 280 ms at 120 and
  // 270 (none in cycle 0): two sees in three cycles, each before its decision, and the
  // three starts give the three phases the reference's players show.
  const std::array<std::array<bool, 3>, 3> normal{
      {{true, false, true}, {true, true, false}, {false, true, true}}};
  for (int start = 0; start < 3; ++start) {
    EXPECT_EQ(SeeSchedule::synch(start).by_cycle, normal[static_cast<std::size_t>(start)]) << start;
    for (int rotation = 0; rotation < 3; ++rotation) {
      const SeeSchedule s = SeeSchedule::synch(start, 4, rotation);
      for (long c = 0; c < 30; ++c)
        EXPECT_EQ(
            s.sees(c),
            normal[static_cast<std::size_t>(start)][static_cast<std::size_t>((c + rotation) % 3)]);
    }
  }
  // Wide (8 ticks, 300 ms): one see a window, the tick after the start's think plus 8:
  // 80, 150 or 270 ms. Narrow (2 ticks) and narrow low quality (1 tick): every cycle.
  EXPECT_EQ(SeeSchedule::synch(0, 8).by_cycle, (std::array<bool, 3>{true, false, false}));
  EXPECT_EQ(SeeSchedule::synch(1, 8).by_cycle, (std::array<bool, 3>{false, true, false}));
  EXPECT_EQ(SeeSchedule::synch(2, 8).by_cycle, (std::array<bool, 3>{false, false, true}));
  for (int start = 0; start < 3; ++start) {
    EXPECT_EQ(SeeSchedule::synch(start, 2).by_cycle, (std::array<bool, 3>{true, true, true}));
    EXPECT_EQ(SeeSchedule::synch(start, 1).by_cycle, (std::array<bool, 3>{true, true, true}));
  }
  EXPECT_THROW(SeeSchedule::synch(3), std::invalid_argument);
  EXPECT_THROW(SeeSchedule::synch(0, 3), std::invalid_argument);
}

TEST_F(PerceptionWorld, OurBodyDirectionIsTheCommandedTurnUntilTheNextSee) {
  // The body sense does not report the body direction: after a noisy turn the player
  // believes the turn it commanded until a see (lines and flags) shows the truth.
  WorldModel m;
  m.reset(0, SeeSchedule{}, Rng(1));  // sees on cycles 0 and 1, none on 2
  const Vec2 pos = world_.player(0).pos;
  world_.place_player(0, pos, 0.0);
  m.sense(world_, 1, params_);
  ASSERT_DOUBLE_EQ(m.view().body_deg, 0.0);
  m.act(Command::turn(60.0), params_);  // standing still: the full 60 degrees
  world_.place_player(0, pos, 66.0);    // the server's turn noise gave 10 % more
  m.sense(world_, 2, params_);
  EXPECT_DOUBLE_EQ(m.view().body_deg, 60.0);
  m.act(Command{}, params_);
  m.sense(world_, 3, params_);  // a see
  EXPECT_DOUBLE_EQ(m.view().body_deg, 66.0);
}

TEST(KeepawayPerceptionRules, FarObjectsComeWithoutVelocityAsOftenAsTheServerSays) {
  // [RS] calcNoVelProb: (reported distance - 20) / (40 - 20): never within 18.9 m, always
  // from 40 m, half the time at 30 m (reported as 30.0). Without it the belief keeps its
  // predicted velocity: nil, for a first see.
  const Params params;
  const auto share_without = [&](double x, int n) {
    int without = 0;
    for (int i = 0; i < n; ++i) {
      World w(params);
      for (int j = 0; j < w.num_players(); ++j) w.place_player(j, {-8.0 + 3.0 * j, -60.0}, 0.0);
      w.place_player(0, {0.0, 0.0}, 0.0);
      w.place_ball({x, 0.0}, {0.0, 1.0});
      WorldModel m;
      m.reset(0, SeeSchedule{}, Rng::stream(11, {static_cast<std::uint64_t>(i)}));
      m.sense(w, 0, params);
      if (m.view().ball.vel == Vec2{}) ++without;
    }
    return static_cast<double>(without) / n;
  };
  EXPECT_EQ(share_without(15.0, 50), 0.0);
  EXPECT_EQ(share_without(45.0, 50), 1.0);
  // Binomial(600, 0.5): standard deviation 0.02; 4 of them.
  EXPECT_NEAR(share_without(30.0, 600), 0.5, 0.08);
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
    m.reset(0, SeeSchedule{}, Rng(1));
    m.sense(w, 0, params);  // a see
    ASSERT_EQ(m.view().ball.time, 0);
    if (taker_x == 5.5) {
      EXPECT_EQ(m.view().ball.vel, Vec2{}) << "taker next to the ball";
    } else {
      EXPECT_NEAR(m.view().ball.vel.x, 1.0, 0.1) << "taker far from the ball";
    }
  }
}

// Keeper 0's world model, its sees timed so that cycle `cycle` has none.
WorldModel keeper_blind_at(long cycle) {
  WorldModel m;
  m.reset(0, SeeSchedule::synch(1, 4, static_cast<int>(((2 - cycle) % 3 + 3) % 3)), Rng(1));
  return m;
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
  WorldModel m = keeper_blind_at(bounce);
  for (long c = 0; c < bounce; ++c) {
    m.sense(w, c, params);
    m.act(Command::dash(100.0), params);
    w.dash(0, 100.0);
    w.step(rng);
  }
  m.sense(w, bounce, params);
  ASSERT_LT(m.view().ball.time, bounce);  // a prediction, not a see
  EXPECT_GT(m.view().ball.vel.x, 0.0);    // bounced back, as in the world
  // [UvA] updateBallForCollision: 0.2 m from where we believe we are (our commands'
  // prediction, since the body sense shows we were stopped).
  EXPECT_NEAR(m.view().ball.pos.dist(m.view().pos), 0.2, 1e-9);
}

TEST(KeepawayPerceptionRules, RunningIntoAPlayerLeavesUsWhereOurCommandsWouldHave) {
  // Keeper 0 dashes along +x into taker 3, who stands in its way beside the ball; the
  // overlap rule stops it short and its velocity bounces to -0.1. On that cycle, without a
  // see, [UvA] updateAgentAndBallAfterSense finds the collision in the body sense (its test
  // looks only with the ball near) and keeps the position its commands predicted (as if
  // nobody had been there), not the sensed velocity's, and leaves the ball alone (a player
  // was nearer than it). Ours once moved
  // on by the sensed velocity: against the framework's logged beliefs, takers in contact
  // with a player between sees were 0.63 m off at the median, the framework's 0.27 m.
  const Params params = Params{}.noiseless();
  const auto setup = [](World& w, bool blocker) {
    for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-8.0 + 3.0 * i, 8.0}, 0.0);
    w.place_player(0, {-5.0, 0.0}, 0.0);
    if (blocker) w.place_player(3, {-2.5, 0.0}, 180.0);
    w.place_ball({-2.5, 1.2});
  };
  World w(params), free_run(params);
  setup(w, true);
  setup(free_run, false);
  Rng rng(0);
  long bump = -1;
  {
    World probe(params);
    setup(probe, true);
    for (long c = 1; c < 10 && bump < 0; ++c) {
      probe.dash(0, 100.0);
      probe.step(rng);
      if (probe.collided(0)) bump = c;
    }
  }
  ASSERT_GT(bump, 1);
  WorldModel m = keeper_blind_at(bump);
  for (long c = 0; c < bump; ++c) {
    m.sense(w, c, params);
    m.act(Command::dash(100.0), params);
    for (World* x : {&w, &free_run}) x->dash(0, 100.0);
    w.step(rng);
    free_run.step(rng);
  }
  m.sense(w, bump, params);
  const View& v = m.view();
  ASSERT_LT(v.ball.time, bump);  // a prediction, not a see
  const Vec2 truth = w.player(0).pos, predicted = free_run.player(0).pos;
  ASSERT_GT(truth.dist(predicted), 0.1);  // the collision held it back
  // The commands' prediction, to the body sense's quantisation of the velocity it started
  // from (0.01 m/cycle, over player_decay).
  EXPECT_LT(v.pos.dist(predicted), 0.01 / params.server.player_decay + 1e-9);
  EXPECT_GT(v.ball.pos.dist(v.pos), 1.0);  // not put 0.2 m from us: no ball collision
}

}  // namespace
}  // namespace testbed::keepaway
