#pragma once
// Summary statistics of a batch of episodes: mean reward with its standard error and
// standard deviation, end-cause shares, simulated time. Shared by `keepaway eval`,
// `testbed eval` and the training champion protocol.
#include <vector>

#include "core/json_file.hpp"
#include "sims/task.hpp"

namespace testbed {

struct EpisodeStats {
  std::size_t episodes = 0;
  double mean = 0, sd = 0, se = 0;
  double out = 0, taken = 0, limit = 0, success = 0;  // shares of end causes / goals
  double simulated_s = 0;
};

EpisodeStats summarise(const std::vector<Outcome>& outcomes);
// {"episodes","mean","stderr","std","out_fraction","taken_fraction","limit_fraction","sim_hours"}
Json to_json(const EpisodeStats& s);

}  // namespace testbed
