#include <stdexcept>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::run {

#define TESTBED_TRAINING(name, Name, id) &k##Name##Training,
TESTBED_LIST_REGISTRY(Registry<TrainingTask>, training_registry, TESTBED_TASKS, TESTBED_TRAINING)
#undef TESTBED_TRAINING

const TrainingTask& read_task(ConfigReader& c) {
  const std::vector<std::string_view> names = training_registry().names();
  // choice() accepts only the registered names, so the search finds one.
  const std::string name = c.choice("train.task", names.front(), names);
  if (const TrainingTask* t = training_registry().find(name)) return *t;
  throw std::logic_error("read_task: no task '" + name + "'");
}

}  // namespace testbed::run
