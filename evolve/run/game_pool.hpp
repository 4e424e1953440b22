#pragma once
// Plays batches of training games of SBB teams in parallel. One episode object per
// worker is reused across games; each game resets from its own stream key, and results
// land at the job's index, so they do not depend on the thread count.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "evolve/sbb/team.hpp"
#include "sims/task.hpp"

namespace testbed::run {

struct GameJob {
  const sbb::Team* team = nullptr;
  int level = 0;
  std::vector<double> start;  // empty: the task's own start
  std::uint64_t stream_key = 0;
};

struct GameResult {
  Outcome outcome;
  std::vector<sbb::Id> winners;           // root members that won a bid
  std::vector<double> last_observation;   // for the bid-profile archive
};

class GamePool {
 public:
  GamePool(const Task& task, int threads);
  // `libraries[l]`: the compiled level-l library, for jobs above level 0.
  std::vector<GameResult> play(std::span<const GameJob> jobs, std::span<const std::vector<sbb::Team>> libraries);
  int threads() const { return threads_; }

 private:
  int threads_;
  std::vector<std::unique_ptr<Episode>> episodes_;
};

}  // namespace testbed::run
