#include "evolve/training/arena.hpp"

namespace testbed::run {

void tally(const Contestants& who, std::span<const GameJob> jobs,
           std::span<const GameResult> results, Evaluation& e) {
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const GameResult& r = results[i];
    e.count(r.outcome);
    e.notes[who.id(jobs[i].contestant)].insert(r.notes.begin(), r.notes.end());
    e.states.push_back(r.last_observation);
  }
}

}  // namespace testbed::run
