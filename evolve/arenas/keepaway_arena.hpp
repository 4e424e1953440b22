#pragma once
// Keepaway scoring (specs/sbb.md 9.3, 9.4): every host plays P games per generation into
// a history of at most Phist games (sliding: the oldest drop out; fill: a full history
// stops playing). The score is the mean duration over the history; in phase 1 selection
// uses phenotypic fitness sharing on the games' end states, in phase 2 the score itself (or
// sharing again, with fitness.sharing_phases = "both").
// Champions: seed 000's protocol at protocol.report_at and each phase's end: every
// surviving host plays host_games games, the best of them (highest mean, then smaller id)
// plays test_games test games; at the end the final champion also plays test_games on
// other field sizes without retraining. All hosts play the same game streams, and every
// test uses the same test streams, so comparisons share their noise.
#include <map>
#include <vector>

#include "evolve/arenas/keepaway_settings.hpp"
#include "evolve/sbb/sharing.hpp"
#include "evolve/training/arena.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::run {

// The end state scaled to [0, 1]: distances to the centre by the half-diagonal, between
// keepers by the diagonal (spec 9.4), clamped (players can end just outside).
std::vector<double> normalised_end_state(std::span<const double> end_state,
                                         const keepaway::Params& p);

class KeepawayArena final : public Arena {
 public:
  KeepawayArena(const keepaway::Params& params, const KeepawayFitness& fitness,
                const Protocol& protocol, std::uint64_t seed, int threads);
  const Task& task() const override { return task_; }
  Evaluation evaluate(const Contestants& who, int level, int generation, GamePool& pool) override;
  void after_selection(const std::vector<Id>& removed, int level, int generation) override;
  void start_level(int) override { histories_.clear(); }
  Json save() const override;
  void load(const Json& state, std::string_view source) override;
  bool reports_at(int generation) const override;
  Champion champion(const Contestants& who, int level, int generation, const Evaluation& evaluation,
                    GamePool& pool) const override;
  std::string champion_line(const Json& report, Id id, int level, int generation) const override;
  std::vector<std::string> measure_final(Champion& champion, const Contestants& who,
                                         Cluster* cluster) const override;
  std::string_view score_unit() const override { return " s"; }

 private:
  keepaway::KeepawayTask task_;
  KeepawayFitness fitness_;
  Protocol protocol_;
  std::uint64_t seed_;
  int threads_;
  std::map<Id, std::vector<sbb::Game>> histories_;  // oldest first
};

}  // namespace testbed::run
