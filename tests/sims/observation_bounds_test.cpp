// Every observation of an episode, the first and the terminal one included, lies within
// its task's observation_bounds(): Python's Box spaces are made from them, and
// Gymnasium's checker warns at any observation outside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sims/acrobot/episode.hpp"
#include "sims/doublepole/episode.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed {
namespace {

struct Reach {
  int observations = 0;
  int at_a_limit = 0;  // observations with some variable exactly on a finite limit
};

// Plays `episodes` episodes of random actions, checking every observation.
Reach play_within_bounds(const Task& task, int episodes, std::uint64_t seed) {
  const ObservationBounds b = task.observation_bounds();
  const auto size = static_cast<std::size_t>(task.observation_size());
  EXPECT_EQ(b.low.size(), size);
  EXPECT_EQ(b.high.size(), size);
  Reach reach;
  auto check = [&](const Episode& e, int episode) {
    const auto obs = e.observation();
    bool on_limit = false;
    for (std::size_t i = 0; i < size; ++i) {
      EXPECT_GE(obs[i], b.low[i]) << task.name() << " episode " << episode << " variable " << i;
      EXPECT_LE(obs[i], b.high[i]) << task.name() << " episode " << episode << " variable " << i;
      on_limit = on_limit || (std::isfinite(b.high[i]) && std::abs(obs[i]) == b.high[i]);
    }
    ++reach.observations;
    reach.at_a_limit += on_limit ? 1 : 0;
  };
  const auto episode = task.make_episode();
  Rng actions = Rng::stream(seed, {1});
  for (int n = 0; n < episodes; ++n) {
    episode->reset({}, Rng::stream(seed, {0, static_cast<std::uint64_t>(n)}));
    check(*episode, n);
    while (!episode->done()) {
      episode->step(static_cast<int>(actions.below(static_cast<std::uint64_t>(task.num_actions()))));
      check(*episode, n);
    }
  }
  return reach;
}

// Rate limits small enough that random torques saturate them often, in both engines: the
// ODE engine re-places the bodies at the clamped rates and reads them back, and the
// bounds must hold for what it reads, not only for what was placed.
class AcrobotSaturated : public ::testing::TestWithParam<acrobot::EngineKind> {};

TEST_P(AcrobotSaturated, RatesStayWithinTheirLimitsAndReachThem) {
  acrobot::Params p = acrobot::Params::for_case(1, GetParam());
  p.model.max_dtheta1 = 0.7;
  p.model.max_dtheta2 = 1.3;
  p.max_decisions = 200;
  const Reach r = play_within_bounds(acrobot::AcrobotTask(p), 300, 3);
  EXPECT_GT(r.at_a_limit, 0) << "no rate reached its limit: the check saw no saturation";
}

INSTANTIATE_TEST_SUITE_P(BothEngines, AcrobotSaturated,
                         ::testing::Values(acrobot::EngineKind::rk4, acrobot::EngineKind::ode),
                         [](const auto& info) { return std::string(engine_name(info.param)); });

TEST(ObservationBounds, AcrobotDefaultsAreTheAnglesAndTheSaturationLimits) {
  const acrobot::Params p = acrobot::Params::for_case(2, acrobot::EngineKind::ode);
  const ObservationBounds b = acrobot::AcrobotTask(p).observation_bounds();
  EXPECT_EQ(b.high, (std::vector<double>{kPi, kPi, 4.0 * kPi, 9.0 * kPi}));
  EXPECT_EQ(b.low, (std::vector<double>{-kPi, -kPi, -4.0 * kPi, -9.0 * kPi}));
  play_within_bounds(acrobot::AcrobotTask(p), 3, 5);
  acrobot::Params free = p;
  free.model.velocity_limits = false;
  const ObservationBounds open = acrobot::AcrobotTask(free).observation_bounds();
  EXPECT_TRUE(std::isinf(open.high[2]) && std::isinf(open.low[3]));
}

TEST(ObservationBounds, AcrobotRefusesAStartOutsideTheRateLimits) {
  acrobot::AcrobotEpisode e(acrobot::Params::for_case(1, acrobot::EngineKind::rk4));
  const double fast[] = {0.0, 0.0, 4.0 * kPi + 0.1, 0.0};
  EXPECT_THROW(e.reset(fast, Rng(0)), std::invalid_argument);
  const double nan[] = {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0};
  EXPECT_THROW(e.reset(nan, Rng(0)), std::invalid_argument);
  const double at_limit[] = {0.0, 0.0, 4.0 * kPi, -9.0 * kPi};
  EXPECT_NO_THROW(e.reset(at_limit, Rng(0)));
}

TEST(ObservationBounds, KeepawayDistancesAreNonNegativeAndAnglesAtMostPi) {
  const keepaway::Params p;
  const keepaway::KeepawayTask task(p);
  const ObservationBounds b = task.observation_bounds();
  const int angles = keepaway::StateLayout(p).teammate_min_taker_angle;
  for (int i = 0; i < task.observation_size(); ++i) {
    EXPECT_EQ(b.low[static_cast<std::size_t>(i)], 0.0);
    EXPECT_EQ(std::isinf(b.high[static_cast<std::size_t>(i)]), i < angles) << i;
  }
  EXPECT_EQ(keepaway::kMaxStateAngle, kPi);  // 180 * (pi / 180) rounds to pi in doubles
  EXPECT_GT(play_within_bounds(task, 20, 11).observations, 20);
}

TEST(ObservationBounds, DoublePoleHasNone) {
  const doublepole::DoublePoleTask task{doublepole::Params{}};
  const ObservationBounds b = task.observation_bounds();
  EXPECT_TRUE(std::all_of(b.high.begin(), b.high.end(), [](double h) { return std::isinf(h); }));
  EXPECT_TRUE(std::all_of(b.low.begin(), b.low.end(), [](double l) { return std::isinf(l); }));
  EXPECT_EQ(b.high.size(), 6u);
}

}  // namespace
}  // namespace testbed
