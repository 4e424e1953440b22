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

}  // namespace
}  // namespace testbed::keepaway
