#include "sims/keepaway/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "sims/keepaway/baselines.hpp"

namespace testbed::keepaway {
namespace {

Outcome play(KeepawayEpisode& e, Baseline b, std::uint64_t seed) {
  Rng policy = Rng::stream(seed, {1});
  e.reset({}, Rng::stream(seed, {0}));
  while (!e.done()) e.step(baseline_action(b, e.observation(), e.params(), policy));
  return e.outcome();
}

// Training keeps each game's end state (SBB's bid-profile archive), and a worker thread's
// episode object plays whichever game comes next: an episode must show nothing of the one
// played before it. A game that ends before any decision once showed the previous game's
// last state, so two-thread runs differed now and then (issue 16's resume mismatches).
TEST(KeepawayEpisode, AnEpisodeEndingBeforeAnyDecisionShowsNothingOfThePreviousOne) {
  const Params p;
  KeepawayEpisode fresh(p), used(p);
  std::uint64_t seed = 0;
  while (seed < 1000) {  // about 2 % of Random's episodes end before a decision
    if (play(fresh, Baseline::random, seed).decisions == 0) break;
    ++seed;
  }
  ASSERT_LT(seed, 1000u) << "no episode without a decision in 1000";
  const std::vector<double> alone(fresh.observation().begin(), fresh.observation().end());
  ASSERT_GT(play(used, Baseline::random, seed + 1).decisions, 0);  // leaves a state behind
  ASSERT_EQ(play(used, Baseline::random, seed).decisions, 0);
  const std::vector<double> after(used.observation().begin(), used.observation().end());
  EXPECT_EQ(after, alone);
  EXPECT_EQ(alone, std::vector<double>(alone.size(), 0.0));
}

// rcssserver's drop-ball count runs across keepaway's resets (resetField changes no play
// mode), and Always Hold's ball seldom leaves the start corner, so in one server run an
// episode far shorter than the rule's 100 cycles may end in a drop ball (the reference's
// Always Hold runs: 40 drop balls in 1 251 episodes, docs/keepaway.md). Ours does so in a
// session and never with every episode afresh.
TEST(KeepawayEpisode, InOneServerSessionTheDropBallCountRunsAcrossResets) {
  const Params p;
  KeepawayEpisode session(p), fresh(p);
  session.set_server_session(true);
  long short_with_drop = 0, fresh_short_with_drop = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    play(session, Baseline::always_hold, seed);
    play(fresh, Baseline::always_hold, seed);
    const long rule = p.server.drop_ball_time;
    short_with_drop += session.cycles() < rule && !session.drop_ball_cycles().empty();
    fresh_short_with_drop += fresh.cycles() < rule && !fresh.drop_ball_cycles().empty();
    if (seed == 0) {
      EXPECT_EQ(session.cycles(), fresh.cycles());  // a session's first starts afresh
    }
  }
  EXPECT_GT(short_with_drop, 0);
  EXPECT_EQ(fresh_short_with_drop, 0);
}

TEST(KeepawayEpisode, ResetFollowsTheServersDistribution) {
  const Params p;
  KeepawayEpisode e(p);
  std::array<int, 3> slot0{};
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    e.reset({}, Rng::stream(7, {static_cast<std::uint64_t>(i)}));
    ++slot0[static_cast<std::size_t>(e.keeper_in_slot(0))];
  }
  // k0 is uniform: each keeper starts in slot 0 a third of the time; binomial sd 25.8, 5 sd.
  for (int c : slot0) EXPECT_NEAR(c, n / 3, 5 * std::sqrt(n * (1.0 / 3) * (2.0 / 3)));
}

TEST(KeepawayEpisode, StartPositionsAreTheServersBoxes) {
  // Look at the positions right after the reset, before anyone moves: record cycle 0.
  const Params p;
  KeepawayEpisode e(p);
  KeepawayTrajectory t;
  e.record_to(&t);
  for (int i = 0; i < 300; ++i) {
    e.reset({}, Rng::stream(8, {static_cast<std::uint64_t>(i)}));
    const KeepawayFrame& f = t.frames.front();
    EXPECT_DOUBLE_EQ(f.ball_x, -6.0);
    EXPECT_DOUBLE_EQ(f.ball_y, -6.0);
    const Vec2 corners[3] = {{-10, -10}, {10, -10}, {10, 10}};
    for (int slot = 0; slot < 3; ++slot) {
      const PlayerPose& k = f.players[static_cast<std::size_t>(e.keeper_in_slot(slot))];
      EXPECT_LE(std::abs(k.x - corners[slot].x), 3.0 + 1e-6);
      EXPECT_LE(std::abs(k.y - corners[slot].y), 3.0 + 1e-6);
    }
    for (int taker = 3; taker < 5; ++taker) {
      const PlayerPose& k = f.players[static_cast<std::size_t>(taker)];
      EXPECT_LE(std::abs(k.x + 10.0), 3.0 + 1e-6);
      EXPECT_LE(std::abs(k.y - 10.0), 3.0 + 1e-6);
    }
  }
}

TEST(KeepawayEpisode, DecisionsComeFromKeepersWithTheBall) {
  KeepawayEpisode e(Params{});
  e.reset({}, Rng::stream(3, {0}));
  int decisions = 0;
  while (!e.done()) {
    ASSERT_GE(e.decider(), 0);
    ASSERT_LT(e.decider(), 3);
    // Its own view said kickable; the truth agrees within what the view cannot know
    // between two sees: the overlap rule may have pushed the ball out of the holder's body
    // (up to the 0.385 m of ball + player radius) without the holder predicting it, and a
    // holder the body sense shows in a collision believes where its commands would have
    // taken it ([UvA] updateAgentAndBallAfterSense), up to a cycle's top speed (1.05 m)
    // from where the collision left it.
    EXPECT_LT(e.world().player(e.decider()).pos.dist(e.world().ball().pos),
              1.085 + 0.385 + e.params().server.player_speed_max);
    EXPECT_EQ(e.observation().size(), 13u);
    e.step(0);
    ++decisions;
  }
  const Outcome o = e.outcome();
  EXPECT_EQ(o.decisions, decisions);
  EXPECT_TRUE(o.end_cause == "out" || o.end_cause == "taken");
  EXPECT_DOUBLE_EQ(o.reward, e.duration_s());
  EXPECT_EQ(o.terminal_state.size(), 5u);
  EXPECT_THROW(e.step(0), std::logic_error);
}

TEST(KeepawayEpisode, RejectsBadActionsAndStarts) {
  KeepawayEpisode e(Params{});
  e.reset({}, Rng::stream(4, {0}));
  ASSERT_FALSE(e.done());
  EXPECT_THROW(e.step(3), std::out_of_range);
  EXPECT_THROW(e.step(-1), std::out_of_range);
  const std::array<double, 1> start{1.0};
  EXPECT_THROW(e.reset(start, Rng(0)), std::invalid_argument);
}

TEST(KeepawayEpisode, SameStreamGivesBitIdenticalEpisodes) {
  KeepawayEpisode a(Params{}), b(Params{});
  KeepawayTrajectory ta, tb;
  a.record_to(&ta);
  b.record_to(&tb);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Outcome oa = play(a, Baseline::random, seed);
    const Outcome ob = play(b, Baseline::random, seed);
    EXPECT_EQ(oa.simulated_s, ob.simulated_s);
    EXPECT_EQ(oa.terminal_state, ob.terminal_state);
    EXPECT_EQ(to_json(ta), to_json(tb));
  }
}

TEST(KeepawayEpisode, ResultsDoNotDependOnThreadCount) {
  const Params p;
  const KeepawayTask task(p);
  auto factory = [&](std::size_t i) -> std::unique_ptr<Policy> {
    return std::make_unique<KeepawayBaselinePolicy>(Baseline::random, p, Rng::stream(9, {i, 1}));
  };
  const auto one = evaluate_episodes(task, factory, 40, 9, 1);
  const auto three = evaluate_episodes(task, factory, 40, 9, 3);
  ASSERT_EQ(one.size(), three.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].simulated_s, three[i].simulated_s) << i;
    EXPECT_EQ(one[i].terminal_state, three[i].terminal_state) << i;
  }
}

TEST(KeepawayEpisode, LargerTeamsAndRegionsRun) {
  struct Case {
    int k, t;
    double size;
  };
  for (Case c : {Case{4, 3, 30.0}, Case{5, 4, 40.0}, Case{3, 2, 5.0}, Case{2, 1, 100.0}}) {
    Params p;
    p.keepers = c.k;
    p.takers = c.t;
    p.length = p.width = c.size;
    p.max_cycles = 20000;
    KeepawayEpisode e(p);
    for (std::uint64_t s = 0; s < 5; ++s) {
      const Outcome o = play(e, Baseline::hand_coded, s);
      EXPECT_GT(o.simulated_s, 0.0);
      EXPECT_EQ(o.terminal_state.size(), static_cast<std::size_t>(2 * c.k - 1));
      EXPECT_NE(o.end_cause, "running");
    }
    EXPECT_EQ(e.observation().size(), static_cast<std::size_t>(4 * c.k + 2 * c.t - 3));
  }
}

TEST(KeepawayEpisode, MaxCyclesCapsAnEpisode) {
  Params p = Params{}.noiseless();
  p.max_cycles = 30;
  KeepawayEpisode e(p);
  const Outcome o = play(e, Baseline::always_hold, 1);
  EXPECT_LE(o.simulated_s, 3.0 + 1e-12);
  if (o.end_cause == "limit") {
    EXPECT_DOUBLE_EQ(o.simulated_s, 3.0);
  }
}

TEST(KeepawayEpisode, TheFrameworksInterceptModelPlaysItsOwnGamesDeterministically) {
  // keepaway.intercept_model = "framework" changes who intercepts and where the others get
  // open, so some of 30 hand-coded games end otherwise; replayed, each is the same game.
  Params framework;
  framework.intercept_model = InterceptModel::framework;
  KeepawayEpisode ours(Params{}), theirs(framework), again(framework);
  int differ = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const Outcome a = play(ours, Baseline::hand_coded, seed);
    const Outcome b = play(theirs, Baseline::hand_coded, seed);
    const Outcome c = play(again, Baseline::hand_coded, seed);
    EXPECT_EQ(b.simulated_s, c.simulated_s) << seed;
    EXPECT_EQ(b.terminal_state, c.terminal_state) << seed;
    differ += a.simulated_s != b.simulated_s ? 1 : 0;
  }
  EXPECT_GT(differ, 0) << "the option changed no game";
}

}  // namespace
}  // namespace testbed::keepaway
