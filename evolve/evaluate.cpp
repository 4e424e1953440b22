#include "evolve/evaluate.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "evolve/rollout.hpp"

namespace testbed {

std::vector<Outcome> evaluate_episodes(const Task& task, const PolicyFactory& make_policy,
                                       std::size_t episodes, std::uint64_t seed, int threads,
                                       const EpisodeHook& hook) {
  std::vector<Outcome> outcomes(episodes);
  // One episode object (world) per worker, reused across its episodes; no more workers
  // than episodes (parallel_for uses no more threads than that either).
  const int workers = static_cast<int>(std::clamp<std::size_t>(episodes, 1, static_cast<std::size_t>(std::max(1, threads))));
  std::vector<std::unique_ptr<Episode>> worlds(static_cast<std::size_t>(workers));
  for (auto& w : worlds) w = task.make_episode();
  parallel_for(episodes, workers, [&](std::size_t i, int worker) {
    Episode& e = *worlds[static_cast<std::size_t>(worker)];
    std::unique_ptr<Policy> policy = make_policy(i);
    outcomes[i] = rollout(e, *policy, {}, Rng::stream(seed, {i}));
    if (hook) hook(i, e);
  });
  return outcomes;
}

}  // namespace testbed
