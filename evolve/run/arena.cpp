#include "evolve/run/arena.hpp"

namespace testbed::run {

void tally(std::span<const GameJob> jobs, std::span<const GameResult> results, Evaluation& e) {
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const GameResult& r = results[i];
    ++e.games;
    e.decisions += r.outcome.decisions;
    e.simulated_s += r.outcome.simulated_s;
    e.winners[jobs[i].team->host_id].insert(r.winners.begin(), r.winners.end());
    e.states.push_back(r.last_observation);
  }
}

}  // namespace testbed::run
