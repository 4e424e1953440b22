#include "evolve/arenas/doublepole_generalisation.hpp"

#include "evolve/play/rollout.hpp"
#include "sims/doublepole/episode.hpp"

namespace testbed {

namespace {

doublepole::DoublePoleEpisode episode_of(doublepole::Params p, int max_decisions) {
  p.max_decisions = max_decisions;
  return doublepole::DoublePoleEpisode(p);
}

}  // namespace

int doublepole_long_test(const doublepole::Params& params, Policy& policy) {
  doublepole::DoublePoleEpisode episode = episode_of(params, doublepole::kLongTest);
  rollout(episode, policy, {}, Rng(0));
  return episode.balanced();
}

int doublepole_generalisation(const doublepole::Params& params,
                              const std::function<std::unique_ptr<Policy>()>& make) {
  doublepole::DoublePoleEpisode episode = episode_of(params, doublepole::kGeneralisationSteps);
  int solved = 0;
  for (const std::vector<double>& start : doublepole::generalisation_starts())
    solved += rollout(episode, *make(), start, Rng(0)).success ? 1 : 0;
  return solved;
}

}  // namespace testbed
