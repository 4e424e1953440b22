#include <stdexcept>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::run {

namespace {
Registry<TrainingTask>& registry() {
#define TESTBED_TRAINING(name, Name, id) &k##Name##Training,
  static Registry<TrainingTask> tasks{TESTBED_TASKS(TESTBED_TRAINING)};
#undef TESTBED_TRAINING
  return tasks;
}
}  // namespace

const std::vector<const TrainingTask*>& training_tasks() { return registry().all(); }

void add_training_task(const TrainingTask& task) { registry().add(task); }

const TrainingTask& read_task(ConfigReader& c) {
  const std::vector<std::string_view> names = registry().names();
  // choice() accepts only the registered names, so the search finds one.
  const std::string name = c.choice("train.task", names.front(), names);
  if (const TrainingTask* t = registry().find(name)) return *t;
  throw std::logic_error("read_task: no task '" + name + "'");
}

}  // namespace testbed::run
