// Each layer expands the one list of tasks (trajectory/task_list.hpp) into its own
// registry: the simulation's (sims/task_registry.cpp), training's
// (evolve/training/training_tasks.cpp) and the command line's (src/app/task_commands.cpp). The
// entries are defined in each task's own files, and one copied from another task's and
// not renamed would put a task in the list under another task's name or id.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/task_commands.hpp"
#include "evolve/play/learner_list.hpp"
#include "evolve/play/stored_policy.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"
#include "sims/task_registry.hpp"
#include "trajectory/task_list.hpp"

namespace testbed::cli {
namespace {

TEST(TaskRegistries, EveryLayersEntryCarriesTheNameAndIdOfItsLineInTheList) {
  std::vector<std::string> names, ids, sims, sims_ids, training, training_ids, commands;
#define TESTBED_NAME_AND_ID(name, Name, id) \
  names.emplace_back(#name);                \
  ids.emplace_back(id);
  TESTBED_TASKS(TESTBED_NAME_AND_ID)
#undef TESTBED_NAME_AND_ID
  for (const TaskInfo* t : registered_tasks()) {
    sims.emplace_back(t->name);
    sims_ids.emplace_back(t->id);
  }
  for (const run::TrainingTask* t : run::training_tasks()) {
    training.emplace_back(t->name);
    training_ids.emplace_back(t->id);
  }
  for (const TaskCommands* t : task_commands()) commands.emplace_back(t->name);
  EXPECT_EQ(sims, names);
  EXPECT_EQ(training, names);
  EXPECT_EQ(commands, names);
  EXPECT_EQ(sims_ids, ids);
  EXPECT_EQ(training_ids, ids);
}

TEST(TaskRegistries, EveryTaskCanBeEvaluatedAndRendered) {
  for (const TaskCommands* t : task_commands()) {
    EXPECT_NE(t->eval, nullptr) << t->name;
    EXPECT_NE(t->render, nullptr) << t->name;
    EXPECT_TRUE(t->crossval || t->check_suite) << t->name << " has no crossval suite";
  }
}

// The learners' list (evolve/play/learner_list.hpp) likewise: the training registration and the
// policy-file format of each line carry its name and id, in the list's order.
TEST(LearnerRegistries, EveryLearnersEntryCarriesTheNameAndIdOfItsLineInTheList) {
  std::vector<std::string> names, ids, training, training_ids, formats, own_formats;
#define TESTBED_NAME_AND_ID(name, Name, id) \
  names.emplace_back(#name);                \
  ids.emplace_back(id);
  TESTBED_LEARNERS(TESTBED_NAME_AND_ID)
#undef TESTBED_NAME_AND_ID
  for (const run::TrainingLearner* l : run::training_learners()) {
    training.emplace_back(l->name);
    training_ids.emplace_back(l->id);
    own_formats.emplace_back(l->policy_format->algorithm);
    EXPECT_TRUE(l->read_config && l->make && l->population) << l->name;
    EXPECT_GE(l->max_levels, l->default_levels) << l->name;
  }
  for (const StoredPolicyFormat* f : stored_policy_formats()) formats.emplace_back(f->algorithm);
  EXPECT_EQ(training, names);
  EXPECT_EQ(training_ids, ids);
  EXPECT_EQ(formats, names);
  EXPECT_EQ(own_formats, names);
}

}  // namespace
}  // namespace testbed::cli
