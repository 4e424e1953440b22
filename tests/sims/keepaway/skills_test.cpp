// The ported UvA/framework skills on hand-built views: the pass speed of kickTo and the
// cases of interceptClose.
#include "sims/keepaway/skills.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace testbed::keepaway {
namespace {

// Keeper 0 at the origin at rest, body along +x; the ball at `ball`, at rest; the other
// players far away unless a test moves them. Every belief is current.
View view_with_ball(Vec2 ball, double body_deg = 0.0) {
  View v;
  v.self = 0;
  v.now = 10;
  v.body_deg = body_deg;
  v.ball = Belief::seen(ball, {}, 0.0, v.now);
  for (int i = 0; i < 5; ++i) {
    v.players[static_cast<std::size_t>(i)] = Belief::seen({-9.0 + 4.0 * i, 9.0}, {}, 0.0, v.now);
  }
  v.players[0] = Belief::seen(v.pos, v.vel, v.body_deg, v.now);
  return v;
}

TEST(KeepawaySkills, PassSpeedIsTheGeometricSeriesCutToWholeCycles) {
  const Skills skills{Params{}};
  // 10 m at end speed 1.2: ln(10 (1/0.94 - 1) / 1.2 + 1) / ln(1/0.94) = 6.89 -> 7 terms,
  // so 1.2 / 0.94^7 = 1.851 m/cycle (the continuous 1.2 + 10 x 0.06 would be 1.8).
  EXPECT_NEAR(skills.kick_speed_to_travel(10.0, 1.2), 1.2 / std::pow(0.94, 7), 1e-12);
  // 3 m: 2.39 -> 2 terms.
  EXPECT_NEAR(skills.kick_speed_to_travel(3.0, 1.2), 1.2 / std::pow(0.94, 2), 1e-12);
  // End speed 0: the infinite series, d (1 - decay).
  EXPECT_NEAR(skills.kick_speed_to_travel(10.0, 0.0), 10.0 * 0.06, 1e-12);
}

TEST(KeepawaySkills, InterceptCloseTurnsToTheHeadingUnlessAnOpponentIsNear) {
  // Facing +y with the ball at (0.6, 0.3): a dash of 50 along the body brings it within
  // reach, and so does turning on the spot. With nobody within 3 m the framework turns to
  // its desired heading, 0 degrees (at rest the moment is the angle itself); with a
  // taker 2.7 m away it dashes.
  const Params params;
  const Skills skills{params};
  View v = view_with_ball({0.6, 0.3}, 90.0);
  const std::optional<Command> alone = skills.intercept_close(v);
  ASSERT_TRUE(alone.has_value());
  ASSERT_EQ(alone->kind, Command::Kind::turn);
  EXPECT_NEAR(alone->moment, -90.0, 1e-9);

  v.players[3].pos = {2.5, 1.0};
  const std::optional<Command> pressed = skills.intercept_close(v);
  ASSERT_TRUE(pressed.has_value());
  ASSERT_EQ(pressed->kind, Command::Kind::dash);
  EXPECT_NEAR(pressed->power, 0.3 / 0.006, 1e-9);
  BodyState me{v.pos, v.vel, v.body_deg};
  skills.predict_move(me, *pressed);
  EXPECT_LT(me.pos.dist(v.ball.pos), 0.95 * params.server.kickable_distance());
}

TEST(KeepawaySkills, InterceptCloseGivesNothingForAFarBall) {
  // Beyond 3 x 1.05 + 1.94 x 3.0 + 1.085 = 10.06 m it cannot apply.
  const Skills skills{Params{}};
  EXPECT_FALSE(skills.intercept_close(view_with_ball({10.5, 0.0})).has_value());
  EXPECT_TRUE(skills.intercept_close(view_with_ball({1.5, 0.0})).has_value());
}

// [UvA] predictNrCyclesToPoint for another player, by hand. Full-power dashes from rest
// cover 0.6, 0.84, 0.936, 0.974 m (speed + 100 x 0.006, then x 0.4): 3.5 m, less the
// kickable 1.085 m, takes 4 of them; from the 0.3 m/cycle assumed for stale motion, 3
// (0.9, 0.96, 0.984).
View view_with_runner(Vec2 seen, double body_deg, long motion_age, long position_age) {
  View v = view_with_ball({0.0, 5.0});
  Belief& b = v.players[1];
  b.pos = b.seen_pos = seen;
  b.vel = b.seen_vel = Vec2{};
  b.body_deg = body_deg;
  b.time = v.now - position_age;
  b.motion_time = v.now - motion_age;
  return v;
}

TEST(KeepawaySkills, CyclesToPointCountsTurnsThenFullPowerDashes) {
  const Skills skills{Params{}};
  const Vec2 target{0.0, 5.0};
  // Seen now at rest, facing the point 3.5 m away: four dashes.
  EXPECT_EQ(skills.cycles_to_point(view_with_runner({-3.5, 5.0}, 0.0, 0, 0), 1, target), 4);
  // Facing away: one turn (180 degrees at rest is within the moment limit) first.
  EXPECT_EQ(skills.cycles_to_point(view_with_runner({-3.5, 5.0}, 180.0, 0, 0), 1, target), 5);
  // Motion seen 5 cycles ago: taken to face the point at 0.3 m/cycle, three dashes; the
  // position's age does not count for a teammate (cycles start at 0).
  EXPECT_EQ(skills.cycles_to_point(view_with_runner({-3.5, 5.0}, 180.0, 5, 2), 1, target), 3);
  // Motion seen a cycle ago: the count starts a cycle back, from where it was seen.
  EXPECT_EQ(skills.cycles_to_point(view_with_runner({-3.5, 5.0}, 0.0, 1, 1), 1, target), 3);
  // Within kicking distance of the point: none.
  EXPECT_EQ(skills.cycles_to_point(view_with_runner({-1.0, 5.0}, 90.0, 0, 0), 1, target), 0);
}

TEST(KeepawaySkills, CyclesToPointStartsAnOpponentWithStaleMotionTwoCyclesBack) {
  const Skills skills{Params{}};
  View v = view_with_runner({-3.5, 5.0}, 180.0, 5, 2);
  v.players[3] = v.players[1];  // a taker, as the framework's keeper sees it
  // "Otherwise too optimistic": -2, then the three dashes; a position seen 2 cycles ago
  // keeps that (max(-2, -2)).
  EXPECT_EQ(skills.cycles_to_point(v, 3, {0.0, 5.0}), 1);
}

TEST(KeepawaySkills, CyclesToBallFollowsTheRollingBall) {
  const Skills skills{Params{}};
  View v = view_with_runner({-3.5, 5.0}, 0.0, 0, 0);
  // A ball at rest: the cycles to where it lies.
  EXPECT_EQ(skills.cycles_to_ball(v, 1), skills.cycles_to_point(v, 1, v.ball.pos));
  // Rolling towards the runner at 1 m/cycle: after 1 cycle the ball is 2.5 m from it,
  // too far to test (2.5 / 1.05 >= 2); after 2 it is at -1.94 m, 1.56 m away, which one
  // dash reaches. The framework answers that count, 1, and stops (2 > 1).
  v.ball.vel = {-1.0, 0.0};
  EXPECT_EQ(skills.cycles_to_ball(v, 1), 1);
  EXPECT_EQ(skills.cycles_to_point(v, 1, skills.ball_after(v, 2)), 1);
  // Beyond 40 m the framework gives 101 without predicting.
  v.players[1].pos = {-45.0, 5.0};
  EXPECT_EQ(skills.cycles_to_ball(v, 1), 101);
}

TEST(KeepawayCommands, TheServerGetsTheFrameworksArgumentsTruncatedToIntegers) {
  // [UvA] SoccerCommand::makeDashCommand, makeKickCommand and makeTurnCommand print each
  // argument as (int): in the reference's full-precision run the server received 44 094
  // dashes, 7 505 kicks and 30 608 turns, not one with a fraction.
  EXPECT_EQ(as_sent(Command::dash(99.97)).power, 99.0);
  EXPECT_EQ(as_sent(Command::dash(-0.6)).power, 0.0);  // towards zero
  const Command kick = as_sent(Command::kick(41.9, -3.87));
  EXPECT_EQ(kick.kind, Command::Kind::kick);
  EXPECT_EQ(kick.power, 41.0);
  EXPECT_EQ(kick.dir_deg, -3.0);
  EXPECT_EQ(as_sent(Command::turn(-7.99)).moment, -7.0);
  EXPECT_EQ(as_sent(Command{}).kind, Command::Kind::none);
}

}  // namespace
}  // namespace testbed::keepaway
