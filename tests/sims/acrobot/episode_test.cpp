#include "sims/acrobot/episode.hpp"

#include <gtest/gtest.h>

#include "sims/acrobot/baselines.hpp"
#include "sims/acrobot/dynamics.hpp"
#include "sims/acrobot/start_states.hpp"

namespace testbed::acrobot {
namespace {

int run_pump(AcrobotEpisode& e, const State& start) {
  Rng unused(0);
  e.reset(start);
  while (!e.done()) e.step(baseline_action(Baseline::pump, e.state(), unused));
  return e.decisions();
}

struct PumpCase {
  int case_id;
  EngineKind engine;
  int decisions;  // spec section 7: 78 (Case 1) and 335 (Case 2) in every engine at h <= 0.005
};

class PumpFromHanging : public ::testing::TestWithParam<PumpCase> {};

TEST_P(PumpFromHanging, ReachesGoalInTheSpecsDecisionCount) {
  const PumpCase c = GetParam();
  AcrobotEpisode e(Params::for_case(c.case_id, c.engine));
  EXPECT_EQ(run_pump(e, hanging()), c.decisions);
  EXPECT_TRUE(e.reached());
  EXPECT_GT(e.max_tip_height(), 1.0);
  EXPECT_DOUBLE_EQ(e.time_s(), c.decisions * e.params().decision_interval_s);
  const Outcome o = e.outcome();
  EXPECT_EQ(o.end_cause, "goal");
  EXPECT_DOUBLE_EQ(o.reward, c.decisions);
  EXPECT_EQ(o.terminal_state.size(), 4u);
}

INSTANTIATE_TEST_SUITE_P(BothEnginesBothCases, PumpFromHanging,
                         ::testing::Values(PumpCase{1, EngineKind::rk4, 78},
                                           PumpCase{1, EngineKind::ode, 78},
                                           PumpCase{2, EngineKind::rk4, 335},
                                           PumpCase{2, EngineKind::ode, 335}),
                         [](const ::testing::TestParamInfo<PumpCase>& info) {
                           return std::string(engine_name(info.param.engine)) + "_case" +
                                  std::to_string(info.param.case_id);
                         });

TEST(AcrobotEpisode, LcOneTakesLonger) {
  // Spec section 2: lc = 1.0 needs 21.6 s (Case 1), 108 decisions.
  AcrobotEpisode e(Params::for_case(1, EngineKind::rk4, 1.0));
  EXPECT_EQ(run_pump(e, hanging()), 108);
}

TEST(AcrobotEpisode, WrongSignPumpNeverReachesGoal) {
  // Spec section 7: +sign(dtheta1) never reaches the goal; the episode stops at the cap.
  Params p = Params::for_case(1, EngineKind::rk4);
  AcrobotEpisode e(p);
  e.reset(hanging());
  Rng unused(0);
  while (!e.done()) e.step(2 - baseline_action(Baseline::pump, e.state(), unused));
  EXPECT_FALSE(e.reached());
  EXPECT_EQ(e.decisions(), 1000);
  EXPECT_EQ(e.outcome().end_cause, "limit");
  EXPECT_DOUBLE_EQ(e.outcome().reward, 1000);
}

TEST(AcrobotEpisode, GoalIsNotTestedBeforeTheFirstDecision) {
  // Upright at rest: above the goal line at t = 0, yet the episode starts undone and
  // takes one decision (Gymnasium's rule, and how seed 001 counts interactions).
  AcrobotEpisode e(Params::for_case(1, EngineKind::rk4));
  e.reset(State{kPi, 0, 0, 0});
  EXPECT_TRUE(goal_reached(e.params().model, e.state()));
  EXPECT_FALSE(e.done());
  e.step(1);
  EXPECT_TRUE(e.done());
  EXPECT_EQ(e.decisions(), 1);
}

TEST(AcrobotEpisode, RejectsBadActionsAndSteppingAfterTheEnd) {
  AcrobotEpisode e(Params::for_case(1, EngineKind::rk4));
  EXPECT_THROW(e.step(3), std::out_of_range);
  EXPECT_THROW(e.step(-1), std::out_of_range);
  Params p = Params::for_case(1, EngineKind::rk4);
  p.max_decisions = 2;
  AcrobotEpisode short_episode(p);
  short_episode.step(1);
  short_episode.step(1);
  EXPECT_TRUE(short_episode.done());
  EXPECT_THROW(short_episode.step(1), std::logic_error);
}

TEST(AcrobotEpisode, GenericResetTakesStartVectorOrDefault) {
  AcrobotEpisode e(Params::for_case(1, EngineKind::rk4));
  const std::array<double, 4> start{0.5, 0.25, 0.0, 0.0};
  e.reset(start, Rng(0));
  EXPECT_DOUBLE_EQ(e.observation()[0], 0.5);
  EXPECT_DOUBLE_EQ(e.observation()[1], 0.25);
  e.reset({}, Rng(0));
  EXPECT_DOUBLE_EQ(e.observation()[0], 0.0);
  const std::array<double, 2> wrong{1, 2};
  EXPECT_THROW(e.reset(wrong, Rng(0)), std::invalid_argument);
}

TEST(AcrobotEpisode, RecordsOneFramePerDecisionInstant) {
  AcrobotEpisode e(Params::for_case(1, EngineKind::ode));
  AcrobotTrajectory t;
  e.record_to(&t);
  const int decisions = run_pump(e, hanging());
  ASSERT_EQ(t.frames.size(), static_cast<std::size_t>(decisions) + 1);
  EXPECT_TRUE(t.reached);
  EXPECT_EQ(t.decisions, decisions);
  EXPECT_EQ(t.engine, "ode");
  EXPECT_DOUBLE_EQ(t.frames.front().t, 0.0);
  EXPECT_DOUBLE_EQ(t.frames.back().t, decisions * 0.2);
  EXPECT_DOUBLE_EQ(t.frames.back().torque, 0.0);
  EXPECT_DOUBLE_EQ(t.frames.front().torque, -1.0);  // pump at rest: tau = -1
  EXPECT_DOUBLE_EQ(t.frames.back().theta1, e.state().theta1);
}

TEST(AcrobotTask, MakesIndependentEpisodes) {
  AcrobotTask task(Params::for_case(2, EngineKind::rk4));
  EXPECT_EQ(task.observation_size(), 4);
  EXPECT_EQ(task.num_actions(), 3);
  auto a = task.make_episode();
  auto b = task.make_episode();
  a->step(2);
  EXPECT_NE(a->observation()[3], b->observation()[3]);
}

}  // namespace
}  // namespace testbed::acrobot
