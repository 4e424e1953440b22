// The simulation's task registry: every task it lists makes, from a config of defaults,
// a Task of that name whose episodes show observations of the size it says and end.
#include "sims/task_registry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/config.hpp"

namespace testbed {
namespace {

TEST(TaskRegistry, EveryTaskIsMadeFromItsDefaultsAndPlaysAnEpisodeToItsEnd) {
  for (const TaskInfo* info : registered_tasks()) {
    const Config empty = Config::parse("", "defaults");
    ConfigReader reader(empty);
    const std::unique_ptr<Task> task = info->make_task(reader);
    reader.finish();
    ASSERT_NE(task, nullptr) << info->name;
    EXPECT_EQ(task->name(), info->name);
    const std::unique_ptr<Episode> episode = task->make_episode();
    episode->reset({}, Rng::stream(1, {0}));
    long decisions = 0;
    // Every task's episode ends under any policy: a taker wins the ball, the acrobot's
    // decision cap, the double pole's poles fall under a constant push.
    while (!episode->done() && decisions < 200000) {
      ASSERT_EQ(static_cast<int>(episode->observation().size()), task->observation_size())
          << info->name;
      for (double x : episode->observation()) ASSERT_TRUE(std::isfinite(x)) << info->name;
      episode->step(0);
      ++decisions;
    }
    EXPECT_TRUE(episode->done()) << info->name << " after " << decisions << " decisions";
    EXPECT_EQ(episode->outcome().decisions, decisions) << info->name;
  }
}

TEST(TaskRegistry, EveryStartOfEveryStartSetStartsAnEpisode) {
  for (const TaskInfo* info : registered_tasks()) {
    if (!info->start_sets) continue;
    const Config empty = Config::parse("", "defaults");
    ConfigReader reader(empty);
    const std::unique_ptr<Episode> episode = info->make_task(reader)->make_episode();
    for (const StartSet& set : info->start_sets()) {
      EXPECT_FALSE(set.starts.empty()) << info->name << " " << set.name;
      for (const std::vector<double>& start : set.starts) {
        episode->reset(start, Rng(0));
        EXPECT_FALSE(episode->done()) << info->name << " " << set.name;
      }
    }
  }
  // The sizes the benchmarks define (seed 001's 100 acrobot starts, Gruau's 625).
  EXPECT_EQ(find_task("acrobot")->start_sets()[1].starts.size(), 100u);
  EXPECT_EQ(find_task("doublepole")->start_sets()[1].starts.size(), 625u);
}

TEST(TaskRegistry, ATaskIsFoundByNameAndAnUnknownNameIsNot) {
  ASSERT_NE(find_task("acrobot"), nullptr);
  EXPECT_EQ(find_task("acrobot")->name, "acrobot");
  EXPECT_EQ(find_task("pendulum"), nullptr);
}

}  // namespace
}  // namespace testbed
