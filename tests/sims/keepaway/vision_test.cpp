// The server's vision model against its own formulas ([RS] player.cpp Player::change_view,
// visualsenderplayer.cpp sendHighBall / sendHighPlayer, bodysender.cpp): the reference
// players never send change_view, so narrow, wide and low views are checked here only.
#include "sims/keepaway/vision.hpp"

#include <gtest/gtest.h>

#include "core/config.hpp"
#include "core/error.hpp"
#include "sims/keepaway/params.hpp"
#include "sims/keepaway/perception.hpp"
#include "sims/keepaway/world.hpp"

namespace testbed::keepaway {
namespace {

VisionParams restricted(ViewWidth width = ViewWidth::normal,
                        ViewQuality quality = ViewQuality::high) {
  VisionParams v;
  v.visible_angle = 90.0;
  v.width = width;
  v.quality = quality;
  return v;
}

TEST(KeepawayVision, ConeWidthsAndSeeIntervalsAreTheServers) {
  // change_view without synch_see: narrow = visible_angle / 2 every 2 ticks, normal = it
  // every 4, wide = twice it every 8; low quality halves the interval.
  EXPECT_DOUBLE_EQ(restricted(ViewWidth::narrow).cone_deg(), 45.0);
  EXPECT_DOUBLE_EQ(restricted(ViewWidth::normal).cone_deg(), 90.0);
  EXPECT_DOUBLE_EQ(restricted(ViewWidth::wide).cone_deg(), 180.0);
  EXPECT_EQ(restricted(ViewWidth::narrow).see_interval_ticks(), 2);
  EXPECT_EQ(restricted(ViewWidth::normal).see_interval_ticks(), 4);
  EXPECT_EQ(restricted(ViewWidth::wide).see_interval_ticks(), 8);
  EXPECT_EQ(restricted(ViewWidth::narrow, ViewQuality::low).see_interval_ticks(), 1);
  EXPECT_EQ(restricted(ViewWidth::normal, ViewQuality::low).see_interval_ticks(), 2);
  EXPECT_EQ(restricted(ViewWidth::wide, ViewQuality::low).see_interval_ticks(), 4);
  // The benchmark's 360 degrees is unrestricted at normal and wide width, not at narrow.
  VisionParams all;
  EXPECT_FALSE(all.restricted());
  all.width = ViewWidth::narrow;
  EXPECT_TRUE(all.restricted());
}

TEST(KeepawayVision, ConfigKeysAreTheServersNamesAndBadValuesFail) {
  Config c;
  c.set("keepaway.visible_angle=90");
  c.set("keepaway.visible_distance=2.5");
  c.set("keepaway.view_width=\"wide\"");
  c.set("keepaway.view_quality=\"low\"");
  ConfigReader r(c);
  const Params p = read_params(r);
  r.finish();
  EXPECT_DOUBLE_EQ(p.vision.visible_angle, 90.0);
  EXPECT_DOUBLE_EQ(p.vision.visible_distance, 2.5);
  EXPECT_EQ(p.vision.width, ViewWidth::wide);
  EXPECT_EQ(p.vision.quality, ViewQuality::low);
  Config empty;
  ConfigReader re(empty);
  EXPECT_DOUBLE_EQ(read_params(re).vision.visible_angle, 360.0);
  // Out of range, not a mode, or with full perception (which sees everything anyway).
  for (const char* bad : {"keepaway.visible_angle=0", "keepaway.visible_angle=400",
                          "keepaway.visible_distance=-1", "keepaway.view_width=\"huge\"",
                          "keepaway.view_quality=\"medium\""}) {
    Config cb;
    cb.set(bad);
    ConfigReader rb(cb);
    EXPECT_THROW(read_params(rb), ConfigError) << bad;
  }
  Config full;
  full.set("keepaway.perception=\"full\"");
  full.set("keepaway.visible_angle=90");
  ConfigReader rf(full);
  EXPECT_THROW(read_params(rf), ConfigError);
}

TEST(KeepawayVision, TheConeIsStrictAndTheCloseSenseInclusive) {
  const VisionParams v = restricted();
  // fabs(ang) < visible_angle * 0.5: 45 degrees itself is outside.
  EXPECT_EQ(sight(v, 44.999, 10.0), Sight::full);
  EXPECT_EQ(sight(v, -44.999, 10.0), Sight::full);
  EXPECT_EQ(sight(v, 45.0, 10.0), Sight::unseen);
  EXPECT_EQ(sight(v, -45.0, 10.0), Sight::unseen);
  // actual_dist <= VISIBLE_DISTANCE outside it: 3 m itself is sensed.
  EXPECT_EQ(sight(v, 120.0, 3.0), Sight::close);
  EXPECT_EQ(sight(v, 180.0, 2.0), Sight::close);
  EXPECT_EQ(sight(v, 120.0, 3.0001), Sight::unseen);
  // Inside the cone the close range changes nothing.
  EXPECT_EQ(sight(v, 10.0, 1.0), Sight::full);
  EXPECT_EQ(sight(restricted(ViewWidth::narrow), 23.0, 10.0), Sight::unseen);
  EXPECT_EQ(sight(restricted(ViewWidth::wide), 89.0, 10.0), Sight::full);
}

TEST(KeepawayVision, TurnNeckIsClampedAsTheServerClampsIt) {
  Params p;
  World w(p);
  w.place_player(0, {0.0, 0.0}, 0.0);
  w.turn_neck(0, 60.0);
  EXPECT_DOUBLE_EQ(w.player(0).neck_deg, 60.0);
  w.turn_neck(0, 60.0);  // a second one in the same cycle is ignored
  EXPECT_DOUBLE_EQ(w.player(0).neck_deg, 60.0);
  Rng rng(1);
  w.step(rng);
  w.turn_neck(0, 60.0);  // neck angles stop at max_neck_angle (90)
  EXPECT_DOUBLE_EQ(w.player(0).neck_deg, 90.0);
  w.step(rng);
  w.turn_neck(0, -400.0);  // the moment stops at min_neck_moment (-180) first
  EXPECT_DOUBLE_EQ(w.player(0).neck_deg, -90.0);
  // The framework prints the moment as (int), and sends (turn_neck 0) beyond +-180.
  EXPECT_DOUBLE_EQ(as_sent(Command::dash(10.0).with_neck(-37.8)).neck_moment, -37.0);
  EXPECT_DOUBLE_EQ(as_sent(Command::dash(10.0).with_neck(181.2)).neck_moment, 0.0);
  EXPECT_TRUE(as_sent(Command::dash(10.0).with_neck(5.0)).turns_neck);
  EXPECT_FALSE(as_sent(Command::dash(10.0)).turns_neck);
}

// A keeper at the origin facing +x; the ball and every other player placed by the test.
class RestrictedSee : public ::testing::Test {
 protected:
  RestrictedSee() : world_(params()) {
    world_.place_player(0, {0.0, 0.0}, 0.0);
    for (int i = 1; i < world_.num_players(); ++i) world_.place_player(i, {-9.0, 9.0 - i}, 0.0);
    world_.place_ball({-9.0, -9.0});
  }
  static Params params(ViewQuality quality = ViewQuality::high) {
    Params p;
    p.vision = restricted(ViewWidth::normal, quality);
    return p;
  }
  // The keeper's view after one cycle with a see (SeeSchedule's default sees at cycle 0).
  View see_once(const Params& p) {
    WorldModel m;
    m.reset(0, SeeSchedule{}, Rng(1));
    m.sense(world_, 0, p);
    return m.view();
  }
  World world_;
};

TEST_F(RestrictedSee, OnlyTheConeAndTheCloseRangeAreSeen) {
  world_.place_player(1, {10.0, 2.0}, 0.0);   // 11 degrees: in the cone
  world_.place_player(3, {2.0, 2.1}, 0.0);    // 46 degrees, 2.9 m: close
  world_.place_player(4, {0.0, -8.0}, 0.0);   // -90 degrees, 8 m: unseen
  world_.place_ball({-2.0, 0.5});             // behind, 2.06 m: close
  const View v = see_once(params());
  EXPECT_EQ(v.players[1].time, 0);
  EXPECT_EQ(v.players[3].time, 0);
  EXPECT_LT(v.players[4].time, 0);
  EXPECT_EQ(v.ball.time, 0);
  // A close object comes without its velocity or body: the belief keeps the predicted ones.
  EXPECT_EQ(v.players[3].motion_time, Belief{}.motion_time);
  EXPECT_NEAR(v.ball.pos.dist(world_.ball().pos), 0.0, 0.1);
}

TEST_F(RestrictedSee, TheConeFollowsTheNeck) {
  world_.place_player(4, {0.0, -8.0}, 0.0);  // -90 degrees from the body
  world_.turn_neck(0, -90.0);                // the head now faces it
  Rng rng(1);
  world_.step(rng);
  const View v = see_once(params());
  EXPECT_EQ(v.players[4].time, 0);
  EXPECT_DOUBLE_EQ(v.neck_deg, -90.0);
  EXPECT_NEAR(v.players[4].pos.dist(world_.player(4).pos), 0.0, 0.5);
}

TEST_F(RestrictedSee, LowQualityGivesNoDistancesSoNothingIsPlaced) {
  // [UvA] processNewObjectInfo returns when only the direction is known.
  world_.place_player(1, {10.0, 2.0}, 0.0);
  world_.place_ball({5.0, 0.0});
  const View v = see_once(params(ViewQuality::low));
  EXPECT_LT(v.players[1].time, 0);
  EXPECT_LT(v.ball.time, 0);
}

TEST(KeepawayVision, ABallFeltCloseGetsItsVelocityFromTwoSeenPositions) {
  // [UvA] calculateStateBall: behind the keeper, 2 m off, the ball comes as "(B)": no
  // change information. Seen on two cycles in a row, its velocity is its travel between
  // them, decayed; with only the prediction (nothing known yet) it would stay 0.
  Params p;
  p.vision = restricted();
  p.noise.movement = 0.0;  // the ball rolls as the decay says
  World w(p);
  w.place_player(0, {0.0, 0.0}, 0.0);
  for (int i = 1; i < w.num_players(); ++i) w.place_player(i, {-9.0, 9.0 - i}, 0.0);
  w.place_ball({-2.0, 0.5}, {0.3, 0.0});
  WorldModel m;
  m.reset(0, SeeSchedule{}, Rng(1));  // sees on cycles 0 and 1
  m.sense(w, 0, p);
  EXPECT_DOUBLE_EQ(m.view().ball.vel.x, 0.0);
  Rng rng(1);
  w.step(rng);
  m.sense(w, 1, p);
  // The travel (0.3 m) from two positions quantised to 0.1 m in distance and a degree in
  // direction at about 2 m: each within 0.05 + 0.02 m, so the velocity within 0.14.
  const Vec2 truth = w.ball().vel;
  EXPECT_NEAR(m.view().ball.vel.x, truth.x, 0.14);
  EXPECT_NEAR(m.view().ball.vel.y, truth.y, 0.14);
  EXPECT_GT(m.view().ball.vel.x, 0.1);
}

TEST(KeepawayVision, SayMessagesCarryWhatTheFrameworksRulesAllow) {
  // [FW] makeSayMessage: the ball seen this cycle with its velocity within 20 m, the nearest
  // opponent seen within visible_distance; positions as one of 73 characters over the
  // pitch (the cell's lower edge: 106 / 73 m in x, 68 / 73 m in y).
  Params p;
  p.vision = restricted();
  World w(p);
  w.place_player(0, {0.0, 0.0}, 0.0);
  w.place_player(1, {-9.0, 8.0}, 90.0);  // facing +y: the ball is out of its cone
  w.place_player(2, {-9.0, 6.0}, 0.0);
  w.place_player(3, {2.0, 1.0}, 0.0);   // a taker 2.2 m ahead: seen, and close enough
  w.place_player(4, {-6.0, -6.0}, 0.0); // the other taker, unseen
  w.place_ball({8.0, 1.0});
  WorldModel m;
  m.reset(0, SeeSchedule{}, Rng(1));
  m.sense(w, 0, p);
  m.act(Command::turn(0.0), p);
  const SayMessage said = m.say_as_framework(Command::turn(0.0), p);
  ASSERT_TRUE(said.has_ball);
  EXPECT_EQ(said.ball_cycles, 1);
  const double cell_x = 106.0 / 73.0, cell_y = 68.0 / 73.0;
  const double kx = (said.ball_pos.x + 53.0) / cell_x, ky = (said.ball_pos.y + 34.0) / cell_y;
  EXPECT_NEAR(kx, std::round(kx), 1e-9);  // on the grid
  EXPECT_NEAR(ky, std::round(ky), 1e-9);
  EXPECT_LE(said.ball_pos.x, m.view().ball.pos.x);  // the cell's lower edge
  EXPECT_GT(said.ball_pos.x, m.view().ball.pos.x - cell_x);
  EXPECT_EQ(said.opponent, 3);
  // A teammate that has never seen the ball takes it; one that saw it this cycle does not.
  WorldModel mate;
  mate.reset(1, SeeSchedule{}, Rng(2));
  mate.sense(w, 0, p);
  ASSERT_LT(mate.view().ball.time, 0);
  mate.hear_as_framework(said, p);
  EXPECT_NEAR(mate.view().ball.pos.dist(said.ball_pos + said.ball_vel), 0.0, 1e-9);
  EXPECT_EQ(mate.view().ball.time, -2);  // heard with confidence 0.98
  WorldModel self_seen = m;
  const Vec2 before = self_seen.view().ball.pos;
  SayMessage other = said;
  other.speaker = 2;
  self_seen.hear_as_framework(other, p);
  EXPECT_EQ(self_seen.view().ball.pos.x, before.x);
}

TEST(KeepawayVision, AtNormalWidth360DegreesEverythingIsSeen) {
  Params p;  // the benchmark's vision
  World w(p);
  for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-8.0 + 3.0 * i, 2.0 * i - 4.0}, 0.0);
  w.place_ball({-9.0, 8.0});
  WorldModel m;
  m.reset(0, SeeSchedule{}, Rng(1));
  m.sense(w, 0, p);
  for (int i = 1; i < w.num_players(); ++i) EXPECT_EQ(m.view().players[i].time, 0) << i;
  EXPECT_EQ(m.view().ball.time, 0);
}

}  // namespace
}  // namespace testbed::keepaway
