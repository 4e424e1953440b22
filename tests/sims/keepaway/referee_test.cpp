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
    for (int i = 0; i < world_->num_players(); ++i) world_->place_player(i, {-9.0 + 2.0 * i, 9.0}, 0.0);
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
