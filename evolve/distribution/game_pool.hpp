#pragma once
// Plays batches of training games in parallel. One episode object per worker is reused
// across games; each game resets from its own stream key, and results land at the job's
// index, so they do not depend on the thread count. In an MPI job (cluster.hpp) rank r
// plays jobs r, r + N, r + 2N, ... of every batch and all ranks get all the results, so
// they do not depend on the rank count either.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "evolve/distribution/cluster.hpp"
#include "evolve/play/contestants.hpp"
#include "sims/task.hpp"

namespace testbed::run {

struct GameJob {
  std::size_t contestant = 0;
  std::vector<double> start;  // empty: the task's own start
  std::uint64_t stream_key = 0;
};

struct GameResult {
  Outcome outcome;
  std::vector<std::uint64_t> notes;      // what the policy reported, ascending, unique
  std::vector<double> last_observation;  // for the bid-profile archive
};

class GamePool {
 public:
  // `cluster` may be null (one process); it must outlive the pool.
  GamePool(const Task& task, int threads, Cluster* cluster = nullptr);
  std::vector<GameResult> play(const Contestants& who, std::span<const GameJob> jobs);
  int threads() const { return threads_; }
  Cluster* cluster() const { return cluster_; }

 private:
  // Plays jobs[first], jobs[first + stride], ... into their slots of `results`.
  void play_share(const Contestants& who, std::span<const GameJob> jobs, std::size_t first,
                  std::size_t stride, std::vector<GameResult>& results);

  int threads_;
  Cluster* cluster_;
  std::vector<std::unique_ptr<Episode>> episodes_;
};

}  // namespace testbed::run
