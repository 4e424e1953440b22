// A task registers once per layer, each layer listing only what it may know: the
// simulation (sims/task_registry.cpp), training (evolve/run/training_tasks.cpp) and the
// command line (src/app/task_commands.cpp). The three lists must name the same tasks, in
// the same order, with the same ids, or a task would train but not render (or the like).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/task_commands.hpp"
#include "evolve/run/training_task.hpp"
#include "sims/task_registry.hpp"

namespace testbed::cli {
namespace {

TEST(TaskRegistries, EveryLayerListsTheSameTasksInTheSameOrder) {
  std::vector<std::string> sims, training, commands;
  for (const TaskInfo& t : registered_tasks()) sims.emplace_back(t.name);
  for (const run::TrainingTask* t : run::training_tasks()) training.emplace_back(t->name);
  for (const TaskCommands* t : task_commands()) commands.emplace_back(t->name);
  EXPECT_EQ(training, sims);
  EXPECT_EQ(commands, sims);
  for (const run::TrainingTask* t : run::training_tasks())
    EXPECT_EQ(t->id, find_task(t->name)->id) << t->name;
}

TEST(TaskRegistries, EveryTaskCanBeEvaluatedAndRendered) {
  for (const TaskCommands* t : task_commands()) {
    EXPECT_NE(t->eval, nullptr) << t->name;
    EXPECT_NE(t->render, nullptr) << t->name;
    EXPECT_TRUE(t->crossval || t->check_suite) << t->name << " has no crossval suite";
  }
}

}  // namespace
}  // namespace testbed::cli
