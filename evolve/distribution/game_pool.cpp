#include "evolve/distribution/game_pool.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/parallel.hpp"
#include "evolve/distribution/game_result_codec.hpp"
#include "evolve/play/rollout.hpp"

namespace testbed::run {

GamePool::GamePool(const Task& task, int threads, Cluster* cluster)
    : threads_(std::max(1, threads)), cluster_(cluster) {
  for (int w = 0; w < threads_; ++w) episodes_.push_back(task.make_episode());
}

void GamePool::play_share(const Contestants& who, std::span<const GameJob> jobs, std::size_t first,
                          std::size_t stride, std::vector<GameResult>& results) {
  const std::size_t count = jobs.size() > first ? (jobs.size() - first + stride - 1) / stride : 0;
  parallel_for(count, threads_, [&](std::size_t k, int worker) {
    const std::size_t i = first + k * stride;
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
}

std::vector<GameResult> GamePool::play(const Contestants& who, std::span<const GameJob> jobs) {
  std::vector<GameResult> results(jobs.size());
  if (cluster_ == nullptr) {
    play_share(who, jobs, 0, 1, results);
    return results;
  }
  const auto ranks = static_cast<std::size_t>(cluster_->size());
  const auto me = static_cast<std::size_t>(cluster_->rank());
  play_share(who, jobs, me, ranks, results);
  // Each rank's share travels with the fingerprint of the batch it played: ranks that
  // drifted apart (another binary, another config) stop the job instead of mixing results.
  const std::uint64_t batch = batch_fingerprint(who, jobs);
  const std::vector<std::string> parts =
      cluster_->all_gather(encode_share(batch, results, me, ranks));
  for (std::size_t r = 0; r < ranks; ++r) {
    if (r == me) continue;
    if (!decode_share(parts[r], batch, results, r, ranks))
      throw std::runtime_error("MPI rank " + std::to_string(r) +
                               " played another batch of games than rank " + std::to_string(me) +
                               " (the ranks' builds or inputs differ); stopping");
  }
  return results;
}

}  // namespace testbed::run
