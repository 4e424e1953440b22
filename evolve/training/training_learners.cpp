#include <stdexcept>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"

namespace testbed::run {

namespace {
#define TESTBED_LEARNER(name, Name, id) &k##Name##Learner,
TESTBED_LIST_REGISTRY(Registry<TrainingLearner>, registry, TESTBED_LEARNERS, TESTBED_LEARNER)
#undef TESTBED_LEARNER
}  // namespace

const std::vector<const TrainingLearner*>& training_learners() { return registry().all(); }

const TrainingLearner& read_learner(ConfigReader& c) {
  const std::vector<std::string_view> names = registry().names();
  // choice() accepts only the registered names, so the search finds one.
  const std::string name = c.choice("train.algorithm", names.front(), names);
  if (const TrainingLearner* l = registry().find(name)) return *l;
  throw std::logic_error("read_learner: no learner '" + name + "'");
}

bool trains_on(const TrainingLearner& learner, const TrainingTask& task) {
  return learner.trains_on == nullptr || learner.trains_on(task);
}

std::map<std::string, ConfigReader::Value> learner_defaults(const TrainingLearner& learner,
                                                            const TrainingTask& task) {
  const Config empty;
  ConfigReader reader(empty);
  TrainConfig t;
  t.task = &task;
  t.learner = &learner;
  learner.read_config(reader, t);
  return reader.resolved();
}

}  // namespace testbed::run
