#include "evolve/run/game_pool.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "evolve/rollout.hpp"

namespace testbed::run {

GamePool::GamePool(const Task& task, int threads) : threads_(std::max(1, threads)) {
  for (int w = 0; w < threads_; ++w) episodes_.push_back(task.make_episode());
}

std::vector<GameResult> GamePool::play(std::span<const GameJob> jobs, std::span<const std::vector<sbb::Team>> libraries) {
  std::vector<GameResult> results(jobs.size());
  parallel_for(jobs.size(), threads_, [&](std::size_t i, int worker) {
    const GameJob& job = jobs[i];
    GameResult& r = results[i];
    Episode& episode = *episodes_[static_cast<std::size_t>(worker)];
    sbb::SbbPolicy policy(*job.team, job.level, libraries.first(static_cast<std::size_t>(job.level)));
    policy.record_winners(&r.winners);
    r.outcome = rollout(episode, policy, job.start, Rng(job.stream_key));
    const auto obs = episode.observation();
    r.last_observation.assign(obs.begin(), obs.end());
    std::sort(r.winners.begin(), r.winners.end());
    r.winners.erase(std::unique(r.winners.begin(), r.winners.end()), r.winners.end());
  });
  return results;
}

}  // namespace testbed::run
