#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/run/training_task.hpp"

namespace testbed::run {

// The one list of trainable tasks: a new task adds its registration here.
const std::vector<const TrainingTask*>& training_tasks() {
  static const std::vector<const TrainingTask*> tasks{&kKeepawayTraining, &kAcrobotTraining,
                                                      &kDoublePoleTraining};
  return tasks;
}

std::vector<std::string> training_task_names() {
  std::vector<std::string> names;
  for (const TrainingTask* t : training_tasks()) names.emplace_back(t->name);
  return names;
}

const TrainingTask& training_task(std::string_view name) {
  std::string known;
  for (const TrainingTask* t : training_tasks()) {
    if (t->name == name) return *t;
    known += (known.empty() ? "\"" : ", \"") + std::string(t->name) + "\"";
  }
  throw ConfigError("train.task must be one of " + known + " (got \"" + std::string(name) + "\")");
}

const TrainingTask& read_task(ConfigReader& c) {
  std::vector<std::string_view> names;
  for (const TrainingTask* t : training_tasks()) names.push_back(t->name);
  return training_task(c.choice("train.task", names.front(), names));
}

}  // namespace testbed::run
