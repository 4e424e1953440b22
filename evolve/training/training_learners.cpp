#include <stdexcept>

#include "core/config.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"

namespace testbed::run {

const std::vector<const TrainingLearner*>& training_learners() {
#define TESTBED_LEARNER(name, Name, id) &k##Name##Learner,
  static const std::vector<const TrainingLearner*> learners{TESTBED_LEARNERS(TESTBED_LEARNER)};
#undef TESTBED_LEARNER
  return learners;
}

const TrainingLearner& read_learner(ConfigReader& c) {
  std::vector<std::string_view> names;
  for (const TrainingLearner* l : training_learners()) names.push_back(l->name);
  // choice() accepts only the registered names, so the search finds one.
  const std::string name = c.choice("train.algorithm", names.front(), names);
  for (const TrainingLearner* l : training_learners())
    if (l->name == name) return *l;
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
