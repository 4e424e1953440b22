#include "evolve/run/learner_factory.hpp"

#include "evolve/run/neat_learner.hpp"
#include "evolve/run/sbb_learner.hpp"

namespace testbed::run {

std::unique_ptr<Learner> make_learner(const TrainConfig& c, const Task& task) {
  if (c.algorithm == Algorithm::neat) return std::make_unique<NeatLearner>(c.neat, task, c.seed);
  return std::make_unique<SbbLearner>(c.sbb, task, c.seed);
}

}  // namespace testbed::run
