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
  v.ball = Belief{ball, {}, 0.0, v.now};
  for (int i = 0; i < 5; ++i) {
    v.players[static_cast<std::size_t>(i)] = Belief{{-9.0 + 4.0 * i, 9.0}, {}, 0.0, v.now};
  }
  v.players[0] = Belief{v.pos, v.vel, v.body_deg, v.now};
  return v;
}

TEST(KeepawaySkills, PassSpeedIsTheGeometricSeriesCutToWholeCycles) {
  const Skills skills{Params{}};
  // 10 m at end speed 1.2: ln(10 (1/0.94 - 1) / 1.2 + 1) / ln(1/0.94) = 6.89 -> 7 terms,
  // so 1.2 / 0.94^7 = 1.851 m/cycle (the continuous 1.2 + 10 x 0.06 would be 1.8).
  EXPECT_NEAR(skills.kick_speed_to_travel(10.0, 1.2), 1.2 / std::pow(0.94, 7), 1e-12);
  // 3 m: 2.30 -> 2 terms.
  EXPECT_NEAR(skills.kick_speed_to_travel(3.0, 1.2), 1.2 / std::pow(0.94, 2), 1e-12);
  // End speed 0: the infinite series, d (1 - decay).
  EXPECT_NEAR(skills.kick_speed_to_travel(10.0, 0.0), 10.0 * 0.06, 1e-12);
}

TEST(KeepawaySkills, InterceptCloseDashesOnceWhenAnOpponentIsNear) {
  const Params params;
  const Skills skills{params};
  View v = view_with_ball({1.5, 0.0});
  v.players[3].pos = {2.5, 1.0};  // a taker 2.7 m away: under interceptClose's 3 m
  const std::optional<Command> c = skills.intercept_close(v);
  ASSERT_TRUE(c.has_value());
  ASSERT_EQ(c->kind, Command::Kind::dash);
  BodyState me{v.pos, v.vel, v.body_deg};
  skills.predict_move(me, *c);
  EXPECT_LT(me.pos.dist(v.ball.pos), 0.95 * params.server.kickable_distance());
}

TEST(KeepawaySkills, InterceptCloseTurnsToTheDesiredHeadingWhenNobodyIsNear) {
  // The ball sits within reach whatever the player does; facing +y, no opponent within
  // 3 m: the framework turns towards its desired heading, 0 degrees.
  const Skills skills{Params{}};
  const View v = view_with_ball({0.6, 0.0}, 90.0);
  const std::optional<Command> c = skills.intercept_close(v);
  ASSERT_TRUE(c.has_value());
  ASSERT_EQ(c->kind, Command::Kind::turn);
  EXPECT_NEAR(c->moment, -90.0, 1e-9);  // at rest the moment is the angle itself
}

TEST(KeepawaySkills, InterceptCloseGivesNothingForAFarBall) {
  // Beyond 3 x 1.05 + 1.94 x 3.0 + 1.085 = 10.06 m it cannot apply.
  const Skills skills{Params{}};
  EXPECT_FALSE(skills.intercept_close(view_with_ball({10.5, 0.0})).has_value());
  EXPECT_TRUE(skills.intercept_close(view_with_ball({1.5, 0.0})).has_value());
}

}  // namespace
}  // namespace testbed::keepaway
