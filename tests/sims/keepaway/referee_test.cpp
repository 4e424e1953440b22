#include "sims/keepaway/referee.hpp"

#include <gtest/gtest.h>

namespace testbed::keepaway {
namespace {

// 3v2 at rest: keeper 0 and taker 3 are moved next to the ball or away as a script says.
class RefereeScript : public ::testing::Test {
 protected:
  explicit RefereeScript(Profile profile = Profile::v19) {
    params_.profile = profile;
    params_.server = ServerParams::for_profile(profile);
    params_ = params_.noiseless();
    world_ = std::make_unique<World>(params_);
    for (int i = 0; i < world_->num_players(); ++i)
      world_->place_player(i, {-9.0 + 2.0 * i, 9.0}, 0.0);
    world_->place_ball({0.0, 0.0});
  }
  // Who stands within kicking distance of the ball this cycle.
  EndCause cycle(bool keeper_near, bool taker_near) {
    world_->place_player(0, keeper_near ? Vec2{-1.0, 0.0} : Vec2{-9.0, 9.0}, 0.0);
    world_->place_player(3, taker_near ? Vec2{1.0, 0.0} : Vec2{-3.0, 9.0}, 0.0);
    return referee_.analyse(*world_);
  }
  Params params_;
  std::unique_ptr<World> world_;
  Referee referee_{Params{}};
};

TEST_F(RefereeScript, TakenNeedsFourTakerCyclesThenOneMoreToDetect) {
  for (int i = 0; i < 4; ++i) ASSERT_EQ(cycle(false, true), EndCause::none) << i;
  EXPECT_EQ(referee_.counter(), 4);
  EXPECT_EQ(cycle(false, false), EndCause::taken);  // detected one cycle after the 4th
}

TEST_F(RefereeScript, CyclesWithNobodyNearKeepTheCount) {
  EXPECT_EQ(cycle(false, true), EndCause::none);
  EXPECT_EQ(cycle(false, false), EndCause::none);
  EXPECT_EQ(cycle(false, true), EndCause::none);
  EXPECT_EQ(cycle(false, false), EndCause::none);
  EXPECT_EQ(referee_.counter(), 2);
}

TEST_F(RefereeScript, KeeperOnlyControlClearsAndContestedCounts) {
  cycle(false, true);
  cycle(true, true);  // both near: the taker still counts
  EXPECT_EQ(referee_.counter(), 2);
  cycle(true, false);  // keeper alone: reset
  EXPECT_EQ(referee_.counter(), 0);
}

TEST_F(RefereeScript, OutWhenTheBallIsNotStrictlyInside) {
  world_->place_ball({9.99, 0.0});
  EXPECT_EQ(referee_.analyse(*world_), EndCause::none);
  world_->place_ball({10.0, 0.0});
  EXPECT_EQ(referee_.analyse(*world_), EndCause::out);
  world_->place_ball({0.0, -10.5});
  EXPECT_EQ(referee_.analyse(*world_), EndCause::out);
}

TEST(RefereeClassic, NeedsFiveCycles) {
  Params p = Params{}.noiseless();
  p.profile = Profile::classic;
  p.server = ServerParams::for_profile(Profile::classic);
  World w(p);
  for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-9.0 + 2.0 * i, 9.0}, 0.0);
  w.place_ball({0.0, 0.0});
  w.place_player(3, {1.0, 0.0}, 0.0);
  Referee r(p);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(r.analyse(w), EndCause::none) << i;
  EXPECT_EQ(r.analyse(w), EndCause::taken);
}

}  // namespace
}  // namespace testbed::keepaway

namespace testbed::keepaway {
namespace {

// The drop-ball rule ([RS] BallStuckRef, clearPlayersFromBall): a ball that stays within
// 3 m of where it was for 100 cycles is dropped and the players near it cleared.
TEST(DropBallReferee, ClearsPlayersFromABallStuckFor100Cycles) {
  const Params p = Params{}.noiseless();
  World w(p);
  for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-9.0 + 4.0 * i, 9.0}, 30.0 * i);
  w.place_player(0, {0.5, 0.0}, 10.0);    // next to the ball
  w.place_player(3, {-0.6, 0.1}, 170.0);  // a taker behind it
  w.place_player(4, {-0.6, 0.45}, 0.0);   // and another beside that one
  w.place_ball({0.0, 0.0}, {0.02, 0.0});
  DropBallReferee referee(p);
  referee.reset(w);
  for (int c = 1; c < 100; ++c) {
    w.place_ball(w.ball().pos, {0.02, 0.0});  // creeping, 2 m in 99 cycles: still "stuck"
    w.place_ball(w.ball().pos + Vec2{0.02, 0.0}, {0.02, 0.0});
    ASSERT_FALSE(referee.analyse(w)) << c;
  }
  ASSERT_TRUE(referee.analyse(w));
  EXPECT_EQ(w.ball().vel.x, 0.0);  // stopped where it lies
  const Vec2 ball = w.ball().pos;
  for (int id : {0, 3, 4}) {
    // On (or, pushed apart by the overlap rule, just outside) the 9.15 + 0.3 m circle.
    EXPECT_GE(w.player(id).pos.dist(ball), 9.45 - 1e-4) << id;
    EXPECT_LE(w.player(id).pos.dist(ball), 9.45 + 0.6) << id;
    EXPECT_EQ(w.player(id).vel.norm(), 0.0) << id;
  }
  EXPECT_NEAR(w.player(0).body_deg, 10.0, 1e-9);                 // body direction kept
  EXPECT_GE(w.player(3).pos.dist(w.player(4).pos), 0.6 - 1e-6);  // no overlap left
  // Players already farther away stay where they were.
  EXPECT_NEAR(w.player(2).pos.x, -1.0, 1e-5);
}

TEST(DropBallReferee, ABallThatMovesOutOfThreeMetresRestartsTheCount) {
  const Params p = Params{}.noiseless();
  World w(p);
  w.place_ball({0.0, 0.0});
  DropBallReferee referee(p);
  referee.reset(w);
  for (int c = 0; c < 99; ++c) ASSERT_FALSE(referee.analyse(w));
  w.place_ball({3.1, 0.0});
  EXPECT_FALSE(referee.analyse(w));  // left the 3 m area: the count starts again
  for (int c = 0; c < 99; ++c) ASSERT_FALSE(referee.analyse(w)) << c;
  EXPECT_TRUE(referee.analyse(w));
}

}  // namespace
}  // namespace testbed::keepaway
