#pragma once
// Double-pole scoring as the NEAT paper's benchmark (docs/doublepole.md): every
// individual plays one episode from the standard start a generation. With velocities its
// fitness is the decisions balanced, and the run is solved by the first individual that
// balances 100 000. Without, fitness is Gruau's damping fitness over 1 000 decisions; each
// generation the best individual is tested for 100 000 decisions and, if it lasts, on the
// 625 generalisation starts (1 000 decisions each): 200 of them solve the run.
// Evaluations count the training episodes up to the solving one.
#include <optional>

#include "evolve/training/arena.hpp"
#include "sims/doublepole/episode.hpp"

namespace testbed::run {

class DoublePoleArena final : public Arena {
 public:
  explicit DoublePoleArena(const doublepole::Params& params);
  const Task& task() const override { return task_; }
  Evaluation evaluate(const Contestants& who, int level, int generation, GamePool& pool) override;
  Json save() const override;
  void load(const Json& state, std::string_view source) override;
  Champion champion(const Contestants& who, int level, int generation, const Evaluation& evaluation,
                    GamePool& pool) const override;
  std::string champion_line(const Json& report, Id id, int level, int generation) const override;
  bool solved() const override { return solved_.has_value(); }
  Json summary_fields() const override;

 private:
  struct Solved {
    Id host = 0;
    long evaluations = 0;
    int generalisation = -1;  // starts solved, without velocities
  };
  // Decisions contestant `c` balances from the standard start, up to 100 000.
  int long_test(const Contestants& who, std::size_t c) const;
  // Generalisation starts contestant `c` balances for 1 000 decisions.
  int generalisation_test(const Contestants& who, std::size_t c) const;

  doublepole::DoublePoleTask task_;
  long evaluations_ = 0;
  std::optional<Solved> solved_;
};

}  // namespace testbed::run
