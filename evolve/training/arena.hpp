#pragma once
// Where individuals (SBB hosts, NEAT genomes, a frozen Sarsa value function) are scored:
// the task-specific half of the generation loop. An arena decides which games each one
// plays in a generation, keeps what fitness needs between
// generations (keepaway game histories, the acrobot point population and its cached
// outcomes), computes the fitness selection uses and the score reports use, names and
// measures champions (the task's champion protocol), and saves and
// restores its state in checkpoints.
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"
#include "evolve/distribution/game_pool.hpp"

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

struct Champion {
  std::size_t index = 0;  // into the contestants
  Json report;            // what the protocol measured
};

// What a task must say is pure; the defaults are those of an arena that keeps nothing
// between generations and reports only at a level's end.
class Arena {
 public:
  virtual ~Arena() = default;
  virtual const Task& task() const = 0;
  // Plays what the contestants need at (level, generation) and scores every one.
  virtual Evaluation evaluate(const Contestants& who, int level, int generation,
                              GamePool& pool) = 0;
  // After selection removed `removed`: forget them; the acrobot also replaces points.
  virtual void after_selection(const std::vector<Id>& /*removed*/, int /*level*/,
                               int /*generation*/) {}
  // A new level starts: nothing learned about the previous level's individuals carries over.
  virtual void start_level(int /*level*/) {}
  // The arena's state in a checkpoint, and restoring it.
  virtual Json save() const { return Json::object(); }
  virtual void load(const Json& /*state*/, std::string_view /*source*/) {}

  // The champion protocol. Whether `generation` is a reporting point besides a level's
  // last generation (which always is).
  virtual bool reports_at(int /*generation*/) const { return false; }
  // Names the champion among `who` at a reporting point and measures it; `evaluation` is
  // this generation's.
  virtual Champion champion(const Contestants& who, int level, int generation,
                            const Evaluation& evaluation, GamePool& pool) const = 0;
  // The progress line that tells of it (host `id`).
  virtual std::string champion_line(const Json& report, Id id, int level, int generation) const = 0;
  // What the final champion is measured on besides, added to its report; returns the
  // progress lines that tell of it.
  virtual std::vector<std::string> measure_final(Champion& /*champion*/,
                                                 const Contestants& /*who*/,
                                                 Cluster* /*cluster*/) const {
    return {};
  }
  // The unit of scores in progress lines: " s", or "" for a plain number.
  virtual std::string_view score_unit() const { return ""; }
  // Whether the task's goal is met: the run ends after this generation (double pole).
  virtual bool solved() const { return false; }
  // What the task adds to summary.json.
  virtual Json summary_fields() const { return Json::object(); }
};

// Collects what every arena reports from a batch of game results: games, decisions,
// simulated time, notes per contestant and the last observations.
void tally(const Contestants& who, std::span<const GameJob> jobs,
           std::span<const GameResult> results, Evaluation& e);

}  // namespace testbed::run
