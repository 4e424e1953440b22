#include "evolve/run/learner_factory.hpp"

#include "evolve/run/neat_learner.hpp"
#include "evolve/run/sarsa_learner.hpp"
#include "evolve/run/sbb_learner.hpp"
#include "evolve/run/training_task.hpp"

namespace testbed::run {

std::unique_ptr<Learner> make_learner(const TrainConfig& c, const Task& task) {
  if (c.algorithm == Algorithm::neat) return std::make_unique<NeatLearner>(c.neat, task, c.seed);
  if (c.algorithm == Algorithm::sarsa) {
    SarsaCoding coding = c.task->sarsa_coding(c);
    return std::make_unique<SarsaLearner>(c.sarsa, std::move(coding.coder), coding.agents,
                                          c.sarsa_episodes, coding.convergence,
                                          SarsaLearner::Limits{c.sarsa_max_hours}, task, c.seed);
  }
  return std::make_unique<SbbLearner>(c.sbb, task, c.seed);
}

}  // namespace testbed::run
