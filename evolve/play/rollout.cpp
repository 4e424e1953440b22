#include "evolve/play/rollout.hpp"

#include <stdexcept>
#include <string>

namespace testbed {

Outcome rollout(Episode& episode, Policy& policy, std::span<const double> start, Rng rng,
                const DecisionObserver& observer) {
  episode.reset(start, rng);
  while (!episode.done()) {
    policy.begin_decision(episode.agent(), episode.reward_clock());
    const int action = policy.act(episode.observation());
    if (action < 0 || action >= episode.num_actions()) {
      throw std::out_of_range("policy '" + policy.name() + "' chose action " +
                              std::to_string(action) + "; allowed 0.." +
                              std::to_string(episode.num_actions() - 1));
    }
    episode.step(action);
    if (observer) observer(episode);
  }
  policy.end_episode(episode.reward_clock());
  return episode.outcome();
}

}  // namespace testbed
