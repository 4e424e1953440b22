// Server physics reproduced in Box2D (specs/keepaway.md section 3). Box2D keeps positions
// in single precision, so positions are compared to 1e-4 m (a float's resolution on a
// 20 m field is about 2e-6 m; 1e-4 leaves room for tens of cycles of rounding).
#include "sims/keepaway/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"

namespace testbed::keepaway {
namespace {

constexpr double kPosTol = 1e-4;

Params quiet(int keepers = 3, int takers = 2) {
  Params p;
  p.keepers = keepers;
  p.takers = takers;
  return p.noiseless();
}

// Puts every player far apart in a corner so only the ones a test uses interact.
void park_all(World& w) {
  for (int i = 0; i < w.num_players(); ++i) w.place_player(i, {-9.0 + 2.0 * i, 9.0}, 0.0);
}

TEST(KeepawayWorld, BallTravelFollowsTheGeometricSeries) {
  World w(quiet());
  park_all(w);
  const double v0 = 2.0;
  w.place_ball({-8.0, -5.0}, {v0, 0.0});
  Rng rng(0);
  for (int n = 1; n <= 30; ++n) {
    w.step(rng);
    const double expected = -8.0 + v0 * (1.0 - std::pow(0.94, n)) / 0.06;
    ASSERT_NEAR(w.ball().pos.x, expected, kPosTol) << "cycle " << n;
    ASSERT_NEAR(w.ball().vel.x, v0 * std::pow(0.94, n), 1e-12) << "cycle " << n;
  }
}

TEST(KeepawayWorld, DashTerminalSpeedIsOneMetrePerCycle) {
  World w(quiet());
  park_all(w);
  w.place_player(0, {-9.0, -5.0}, 0.0);
  w.place_ball({5.0, 5.0});
  Rng rng(0);
  double last = w.player(0).pos.x;
  double step = 0.0;
  for (int n = 0; n < 25; ++n) {
    w.dash(0, 100.0);
    w.step(rng);
    step = w.player(0).pos.x - last;
    last = w.player(0).pos.x;
  }
  // 0.6 / (1 - 0.4) = 1.0 m/cycle (spec section 3.2); v19's speed cap 1.05 does not bind.
  EXPECT_NEAR(step, 1.0, 1e-4);
}

// One (dash -50) from rest on a world with the given server profile: the x it ends at.
double after_negative_dash(Profile profile) {
  Params p = quiet();
  p.profile = profile;
  p.server = ServerParams::for_profile(profile);
  World w(p);
  park_all(w);
  w.place_player(0, {0.0, -5.0}, 0.0);
  w.place_ball({5.0, 5.0});
  Rng rng(0);
  w.dash(0, -50.0);
  w.step(rng);
  return w.player(0).pos.x;
}

TEST(KeepawayWorld, ANegativeDashDoesNothingOnV19) {
  // rcssserver 17+ clamps a dash's power into [min_dash_power = 0, 100] (leg.cpp
  // normalize_dash_power): the framework's (dash -P) is counted and has no effect.
  EXPECT_EQ(after_negative_dash(Profile::v19), 0.0);
}

TEST(KeepawayWorld, ANegativeDashPushesBackwardsAtTheFullRateBeforeV17) {
  // min_dash_power -100 (v15, classic): back_dash_rate is taken from the dash direction
  // argument only, and a plain (dash -P) has direction 0, so it accelerates by P * 0.006
  // backwards.
  for (Profile profile : {Profile::v15, Profile::classic})
    EXPECT_NEAR(after_negative_dash(profile), -50.0 * 0.006, kPosTol) << profile_name(profile);
}

TEST(KeepawayWorld, MinDashPowerIsAConfigKeyWithTheProfileAsDefault) {
  const auto read = [](const std::string& toml) {
    const Config config = Config::parse(toml, "test");
    ConfigReader reader(config);
    return read_params(reader).server.min_dash_power;
  };
  EXPECT_EQ(read(""), 0.0);
  EXPECT_EQ(read("[keepaway]\nprofile = \"v15\""), -100.0);
  EXPECT_EQ(read("[keepaway]\nprofile = \"classic\""), -100.0);
  EXPECT_EQ(read("[keepaway]\nmin_dash_power = -100"), -100.0);
  EXPECT_EQ(read("[keepaway]\nprofile = \"v15\"\nmin_dash_power = -40"), -40.0);
  EXPECT_THROW(read("[keepaway]\nmin_dash_power = 10"), ConfigError);
}

TEST(KeepawayWorld, KickEffectivePowerFollowsTheFormula) {
  struct Case {
    double dir_deg, gap;  // ball direction relative to the body, distance beyond touching
  };
  // 0.69 rather than 0.7: at exactly 1.085 m float positions may round just outside.
  for (Case c : {Case{0.0, 0.0}, Case{90.0, 0.35}, Case{180.0, 0.69}, Case{45.0, 0.1}}) {
    World w(quiet());
    park_all(w);
    w.place_player(0, {0.0, 0.0}, 0.0);
    const double d = 0.3 + 0.085 + c.gap;
    w.place_ball(Vec2::polar(d, c.dir_deg));
    Rng rng(0);
    const Vec2 before = w.ball().pos;
    // Kicked away from the body (kick direction = the ball's direction), so it never
    // crosses the player.
    ASSERT_TRUE(w.kick(0, 100.0, c.dir_deg, rng));
    w.step(rng);
    // accel = power x 0.027 x (1 - 0.25 dir/180 - 0.25 gap/0.7) in the kick direction.
    const double expected = 100.0 * 0.027 * (1.0 - 0.25 * c.dir_deg / 180.0 - 0.25 * c.gap / 0.7);
    const Vec2 moved = w.ball().pos - before;
    EXPECT_NEAR(moved.norm(), expected, kPosTol) << c.dir_deg << " " << c.gap;
    EXPECT_NEAR(norm_deg(moved.dir_deg() - c.dir_deg), 0.0, 1e-3);
  }
}

TEST(KeepawayWorld, KickableDistanceIs1085) {
  World w(quiet());
  park_all(w);
  w.place_player(0, {0.0, 0.0}, 0.0);
  w.place_ball({1.084, 0.0});
  EXPECT_TRUE(w.kickable(0));
  w.place_ball({1.0865, 0.0});
  EXPECT_FALSE(w.kickable(0));
  Rng rng(0);
  EXPECT_FALSE(w.kick(0, 100.0, 0.0, rng));  // the server ignores it
  w.step(rng);
  EXPECT_NEAR(w.ball().pos.x, 1.0865, kPosTol);
}

TEST(KeepawayWorld, OverlapsArePushedApartAndBounceAtMinusATenth) {
  World w(quiet());
  park_all(w);
  w.place_player(0, {0.0, 0.0}, 0.0);
  w.place_player(1, {0.4, 0.0}, 180.0);
  w.place_ball({5.0, 5.0});
  Rng rng(0);
  w.dash(0, 100.0);  // 0.6 m/cycle towards player 1
  w.step(rng);
  const Player& a = w.player(0);
  const Player& b = w.player(1);
  // After moving, player 0 sits at 0.6, past player 1 (at 0.4), overlapping: both are
  // pushed apart along the line between them, symmetrically about the midpoint 0.5, to a
  // distance of 0.6 (player 0 ends on the far side, as the server's rule has it).
  EXPECT_NEAR(std::abs(b.pos.x - a.pos.x), 0.6, kPosTol);
  EXPECT_NEAR(0.5 * (a.pos.x + b.pos.x), 0.5, kPosTol);
  // Velocity 0.6 x (-0.1), then the decay 0.4.
  EXPECT_NEAR(a.vel.x, 0.6 * -0.1 * 0.4, 1e-12);
}

TEST(KeepawayWorld, AChainOfOverlapsEndsWhereTheServersTenPassesPutIt) {
  // Cycle 10907 of results/rcss-full-precision/fullprec-nonoise-hand-20, as the diagnostic
  // server build (scripts/rcss-patches/rcssserver-full-precision.patch) traced
  // Stadium::collisions: keeper 1 ran into taker 1, who was pushed into taker 2, and the
  // chain was still in contact when the tenth pass ended the rule. Positions after the
  // move (pass 1's start) and after the tenth pass, as the server printed them.
  const Vec2 keeper1{-2.9334890027115059, 5.6419386710454251};
  const Vec2 taker1{-2.7962096607468441, 5.7249275762598542};
  const Vec2 taker2{-2.1946226950702146, 5.7334678783479376};
  const Vec2 keeper1_end{-3.1463929732666136, 5.5090245617365907};
  const Vec2 taker1_end{-2.6763076916447446, 5.8818737684666482};
  const Vec2 taker2_end{-2.1016206936172068, 5.7094357954499806};
  World w(quiet());
  park_all(w);
  w.place_player(0, keeper1, 0.0);
  w.place_player(3, taker1, 0.0);
  w.place_player(4, taker2, 0.0);
  w.resolve_collisions();
  EXPECT_EQ(w.overlap_passes(), 10);
  // Placing rounds the start to Box2D's single precision; that alone moves the end by
  // 4e-7 m (the server's rule replayed in double from the rounded start). With the passes
  // themselves in single precision it ended 8.6 mm away.
  constexpr double kChainTol = 1e-6;
  EXPECT_LT(w.player(0).pos.dist(keeper1_end), kChainTol);
  EXPECT_LT(w.player(3).pos.dist(taker1_end), kChainTol);
  EXPECT_LT(w.player(4).pos.dist(taker2_end), kChainTol);
}

TEST(KeepawayWorld, ABallOverlappingItsKickerGetsTheUnclampedRate) {
  // rcssserver's Player::kick takes the distance beyond touching as it is, negative when
  // the ball overlaps the kicker (a collision's separation and the next move leave it a
  // little inside): the rate rises above kick_power_rate.
  const ServerParams s = ServerParams::for_profile(Profile::v19);
  const KickGeometry k = kick_geometry(s, {0.3 + 0.085 - 0.05, 0.0}, 0.0);
  EXPECT_NEAR(k.dist_diff, -0.05, 1e-12);
  EXPECT_NEAR(k.rate, 0.027 * (1.0 + 0.25 * 0.05 / 0.7), 1e-12);
}

TEST(KeepawayWorld, TurnIsDividedByInertiaTimesSpeed) {
  World w(quiet());
  park_all(w);
  w.place_player(0, {-9.0, -5.0}, 0.0);
  w.place_ball({5.0, 5.0});
  Rng rng(0);
  for (int n = 0; n < 20; ++n) {
    w.dash(0, 100.0);
    w.step(rng);
  }
  const double speed = w.player(0).vel.norm();
  const double before = w.player(0).body_deg;
  w.turn(0, 90.0, rng);
  EXPECT_NEAR(w.player(0).body_deg - before, 90.0 / (1.0 + 5.0 * speed), 1e-9);
  // At full speed (about 1 m/cycle before decay, 0.4 after) a 180 degree turn moves 60.
}

TEST(KeepawayWorld, OneBodyCommandPerCycle) {
  World w(quiet());
  park_all(w);
  w.place_player(0, {0.0, -5.0}, 0.0);
  w.place_ball({5.0, 5.0});
  Rng rng(0);
  w.dash(0, 100.0);
  w.turn(0, 90.0, rng);  // ignored: the dash was this cycle's body command
  EXPECT_DOUBLE_EQ(w.player(0).body_deg, 0.0);
  w.step(rng);
  w.turn(0, 90.0, rng);  // a new cycle: allowed
  EXPECT_GT(w.player(0).body_deg, 0.0);
}

TEST(KeepawayWorld, MovementNoiseHasTheServersShape) {
  // v19: a vector of length U(0, 0.05 |v|) in a uniform direction, so a ball moving at
  // 2 m/cycle is off by at most 0.1 m after one cycle; classic: each axis U(+-0.05 |v|).
  for (Profile profile : {Profile::v19, Profile::classic}) {
    Params p;
    p.profile = profile;
    p.server = ServerParams::for_profile(profile);
    p.noise = NoiseParams::off();
    p.noise.movement = 1.0;  // movement noise alone
    double max_off = 0.0, mean_sq = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      World w(p);
      park_all(w);
      w.place_ball({0.0, 0.0}, {2.0, 0.0});
      Rng rng = Rng::stream(5, {static_cast<std::uint64_t>(i)});
      w.step(rng);
      const Vec2 off = w.ball().pos - Vec2{2.0, 0.0};
      max_off = std::max(max_off, std::max(std::abs(off.x), std::abs(off.y)));
      mean_sq += off.dot(off) / n;
    }
    EXPECT_LE(max_off, 0.1 + kPosTol) << profile_name(profile);
    // E|noise|^2: polar, r = 0.1 U: 0.1^2 / 3 = 3.33e-3; per-axis: 2 x 0.1^2 / 3 = 6.67e-3.
    const double expected = profile == Profile::v19 ? 0.01 / 3.0 : 0.02 / 3.0;
    EXPECT_NEAR(mean_sq, expected, 0.1 * expected) << profile_name(profile);  // ~5 s.e.
  }
}

}  // namespace
}  // namespace testbed::keepaway
