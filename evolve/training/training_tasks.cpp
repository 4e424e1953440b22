#include <stdexcept>

#include "core/config.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::run {

const std::vector<const TrainingTask*>& training_tasks() {
#define TESTBED_TRAINING(name, Name, id) &k##Name##Training,
  static const std::vector<const TrainingTask*> tasks{TESTBED_TASKS(TESTBED_TRAINING)};
#undef TESTBED_TRAINING
  return tasks;
}

const TrainingTask& read_task(ConfigReader& c) {
  std::vector<std::string_view> names;
  for (const TrainingTask* t : training_tasks()) names.push_back(t->name);
  // choice() accepts only the registered names, so the search finds one.
  const std::string name = c.choice("train.task", names.front(), names);
  for (const TrainingTask* t : training_tasks())
    if (t->name == name) return *t;
  throw std::logic_error("read_task: no task '" + name + "'");
}

}  // namespace testbed::run
