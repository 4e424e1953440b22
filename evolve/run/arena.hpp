#pragma once
// Where individuals (SBB hosts, NEAT genomes, a frozen Sarsa value function) are scored:
// the task-specific half of the generation loop. An arena decides which games each one
// plays in a generation, keeps what fitness needs between
// generations (keepaway game histories, the acrobot point population and its cached
// outcomes), computes the fitness selection uses and the score reports use, and saves
// and restores that state in checkpoints.
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"
#include "evolve/run/game_pool.hpp"

namespace testbed::run {

// Random-stream tags: the first id of every stream a run derives from its seed, so the
// streams of different purposes never coincide.
enum StreamTag : std::uint64_t {
  kBreedStream = 1,
  kTrainGameStream = 2,
  kPointStream = 3,
  kArchiveStream = 4,
  kProtocolStream = 5,
  kTestStream = 6,
  kSeedStatesStream = 7,
};

using Id = std::uint64_t;

struct Evaluation {
  std::map<Id, double> selection;           // what selection ranks (shared or raw)
  std::map<Id, double> score;               // what reports show (raw)
  std::map<Id, std::set<Id>> notes;         // per contestant, what its policies reported
  std::vector<std::vector<double>> states;  // one observation per game, in job order
  long games = 0;
  std::int64_t decisions = 0;
  double simulated_s = 0.0;

  // Counts one game's decisions and simulated time.
  void count(const Outcome& o) {
    ++games;
    decisions += o.decisions;
    simulated_s += o.simulated_s;
  }
};

class Arena {
 public:
  virtual ~Arena() = default;
  virtual const Task& task() const = 0;
  // Plays what the contestants need at (level, generation) and scores every one.
  virtual Evaluation evaluate(const Contestants& who, int level, int generation,
                              GamePool& pool) = 0;
  // After selection removed `removed`: forget them; the acrobot also replaces points.
  virtual void after_selection(const std::vector<Id>& removed, int level, int generation) = 0;
  // A new level starts: nothing learned about the previous level's individuals carries over.
  virtual void start_level(int level) = 0;
  virtual Json save() const = 0;
  virtual void load(const Json& state, std::string_view source) = 0;
};

// Collects what every arena reports from a batch of game results: games, decisions,
// simulated time, notes per contestant and the last observations.
void tally(const Contestants& who, std::span<const GameJob> jobs,
           std::span<const GameResult> results, Evaluation& e);

}  // namespace testbed::run
