// Double-pole balancing: the reference equations, the ODE model against them, the episode's
// rules (NEAT 1.2.1's scaling, bounds and Gruau's fitness) and the cross-validation suite.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/math.hpp"
#include "sims/doublepole/crossval.hpp"
#include "sims/doublepole/dynamics.hpp"
#include "sims/doublepole/episode.hpp"

namespace testbed::doublepole {
namespace {

TEST(DoublePoleDynamics, PushingTheCartRightTiltsThePolesLeft) {
  const Model m;
  const State d = derivative(m, State{}, 10.0);
  EXPECT_GT(d.dx, 0.0);
  EXPECT_LT(d.dtheta1, 0.0);
  EXPECT_LT(d.dtheta2, 0.0);
  // The short pole turns faster: the same cart acceleration over a tenth of the length.
  EXPECT_NEAR(d.dtheta2 / d.dtheta1, m.pole1_half / m.pole2_half, 1e-12);
}

TEST(DoublePoleDynamics, ALeaningPoleFallsFurther) {
  State s;
  s.theta1 = 0.1;
  const State d = derivative(Model{}, s, 0.0);
  EXPECT_GT(d.dtheta1, 0.0);
  // Unpushed, the cart moves the other way (momentum is conserved).
  EXPECT_LT(d.dx, 0.0);
}

// One decision (two 0.01 s steps) from a moving start. ODE's step is first order: its
// error is about h^2 ddtheta / 2 a step, and the short pole's ddtheta under a 10 N push is
// about 135 rad/s^2, so 10 x 0.001 s leave 1.3e-3 rad (measured), and halving the step
// halves it. The suite measures 1 s runs.
TEST(DoublePoleEngines, OdeFollowsTheReferenceOverOneDecision) {
  const State start{0.5, -0.3, -0.2, 0.4, 0.1, -0.5};
  const double coarse = pointwise_divergence({start}, 10, 0.02);
  EXPECT_LT(coarse, 2e-3);
  EXPECT_NEAR(coarse / pointwise_divergence({start}, 20, 0.02), 2.0, 0.1);
}

TEST(DoublePoleEpisode, ScalesTheObservationAsNeatDoes) {
  Params p;
  DoublePoleEpisode e(p);
  const State s{1.2, 0.4, 0.26, -1.0, 0.13, 2.0};
  e.reset(s);
  const std::vector<double> want{1.2 / 4.8, 0.4 / 2, 0.26 / 0.52, -1.0 / 2, 0.13 / 0.52, 2.0 / 2};
  ASSERT_EQ(e.observation().size(), 6u);
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_DOUBLE_EQ(e.observation()[i], want[i]);
  p.velocities = false;
  DoublePoleEpisode positions(p);
  positions.reset(s);
  ASSERT_EQ(positions.observation().size(), 3u);
  EXPECT_DOUBLE_EQ(positions.observation()[1], 0.5);
}

TEST(DoublePoleEpisode, EndsWhenAPoleFallsAndCountsTheBalancedDecisions) {
  Params p;
  DoublePoleEpisode e(p);
  e.reset({}, Rng(0));
  EXPECT_DOUBLE_EQ(e.state().theta1, 0.07);
  // Always pushing left makes the long pole fall right within a second.
  while (!e.done()) e.step(0);
  const Outcome o = e.outcome();
  EXPECT_EQ(o.end_cause, "fell");
  EXPECT_FALSE(o.success);
  EXPECT_LT(o.decisions, 50);
  EXPECT_EQ(o.reward, o.decisions - 1);  // the falling decision is not balanced
  EXPECT_THROW(e.step(0), std::logic_error);
  e.reset({}, Rng(0));
  EXPECT_THROW(e.step(2), std::out_of_range);
  EXPECT_THROW(e.reset(std::vector<double>{1, 2, 3}, Rng(0)), std::invalid_argument);
}

TEST(DoublePoleEpisode, ForceLevelsSpanThePush) {
  Params p;
  EXPECT_DOUBLE_EQ(p.force_of_action(0), -10.0);
  EXPECT_DOUBLE_EQ(p.force_of_action(1), 10.0);
  p.force_levels = 5;
  EXPECT_DOUBLE_EQ(p.force_of_action(2), 0.0);
  EXPECT_DOUBLE_EQ(p.force_of_action(3), 5.0);
}

// Gruau's fitness: 0.1 t / 1000 alone before 100 decisions, then the damping term. Upright
// at rest with no push (the middle of 3 force levels) nothing moves, and the still cart's
// sum of 0 is floored rather than divided by.
TEST(DoublePoleEpisode, DampingFitnessRewardsAQuietCart) {
  Params p;
  p.velocities = false;
  p.force_levels = 3;
  p.max_decisions = 1000;
  DoublePoleEpisode e(p);
  e.reset(std::vector<double>{0, 0, 0, 0, 0, 0}, Rng(0));
  for (int i = 0; i < 99; ++i) e.step(1);
  EXPECT_DOUBLE_EQ(e.outcome().reward, 0.1 * 99 / 1000.0);
  e.step(1);
  EXPECT_DOUBLE_EQ(e.outcome().reward, 0.1 * 100 / 1000.0 + 0.9 * 0.75 / 1e-3);
  // A moving cart scores less than a still one.
  e.reset(std::vector<double>{0, 0.5, 0, 0, 0, 0}, Rng(0));
  for (int i = 0; i < 100; ++i) e.step(1);
  EXPECT_LT(e.outcome().reward, 0.1 * 100 / 1000.0 + 0.9 * 0.75 / 50.0);
}

TEST(DoublePoleEpisode, GeneralisationStartsCoverTheFourRanges) {
  const auto starts = generalisation_starts();
  ASSERT_EQ(starts.size(), 625u);
  EXPECT_NEAR(starts.front()[0], -2.16 * 0.9, 1e-12);  // 0.05 of [-2.16, 2.16]
  EXPECT_NEAR(starts.back()[1], 1.35 * 0.9, 1e-12);
  EXPECT_NEAR(starts.back()[2], 3.6 * 0.9 * kPi / 180, 1e-12);
  for (const auto& s : starts) EXPECT_EQ(s[4], 0.0);
}

TEST(DoublePoleParams, ReadsItsKeysAndDefaultsByVariant) {
  Config c = Config::parse("[doublepole]\nvelocities = false\nengine = \"ode\"\n", "t");
  ConfigReader r(c);
  const Params p = read_params(r);
  r.finish();
  EXPECT_FALSE(p.velocities);
  EXPECT_EQ(p.engine, EngineKind::ode);
  EXPECT_EQ(p.max_decisions, 1000);
  Config bad = Config::parse("[doublepole]\nforce_levels = 1\n", "t");
  ConfigReader rb(bad);
  EXPECT_THROW(read_params(rb), ConfigError);
}

TEST(DoublePoleCrossval, EveryCheckPasses) {
  for (const Check& c : run_crossval()) EXPECT_TRUE(c.pass()) << c.name << " = " << c.value;
}

}  // namespace
}  // namespace testbed::doublepole
