#include "evolve/run/game_pool.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "evolve/rollout.hpp"

namespace testbed::run {

GamePool::GamePool(const Task& task, int threads) : threads_(std::max(1, threads)) {
  for (int w = 0; w < threads_; ++w) episodes_.push_back(task.make_episode());
}

std::vector<GameResult> GamePool::play(const Contestants& who, std::span<const GameJob> jobs) {
  std::vector<GameResult> results(jobs.size());
  parallel_for(jobs.size(), threads_, [&](std::size_t i, int worker) {
    const GameJob& job = jobs[i];
    GameResult& r = results[i];
    Episode& episode = *episodes_[static_cast<std::size_t>(worker)];
    const std::unique_ptr<Policy> policy = who.policy(job.contestant, &r.notes);
    r.outcome = rollout(episode, *policy, job.start, Rng(job.stream_key));
    const auto obs = episode.observation();
    r.last_observation.assign(obs.begin(), obs.end());
    std::sort(r.notes.begin(), r.notes.end());
    r.notes.erase(std::unique(r.notes.begin(), r.notes.end()), r.notes.end());
  });
  return results;
}

}  // namespace testbed::run
