#include "evolve/run/learner_factory.hpp"

#include "evolve/run/neat_learner.hpp"
#include "evolve/run/sarsa_learner.hpp"
#include "evolve/run/sbb_learner.hpp"
#include "sims/keepaway/state_vars.hpp"

namespace testbed::run {

std::unique_ptr<Learner> make_learner(const TrainConfig& c, const Task& task) {
  if (c.algorithm == Algorithm::neat) return std::make_unique<NeatLearner>(c.neat, task, c.seed);
  if (c.algorithm == Algorithm::sarsa)
    return std::make_unique<SarsaLearner>(c.sarsa, keepaway::tile_widths(c.keepaway), c.keepaway.keepers, c.sarsa_episodes,
                                          task, c.seed);
  return std::make_unique<SbbLearner>(c.sbb, task, c.seed);
}

}  // namespace testbed::run
