#pragma once
// Acrobot scoring (specs/sbb.md 9.2): a point population of start states (P live points
// plus the fixed hanging start); every host plays each live point once and its outcome
// is cached per (host, point); each generation Pgap points are replaced with uniform
// probability. Fitness is seed 001 Eq. 2, f = (M - stable) + (1/P) sum (M - point), with
// M = max_decisions and an unreached goal counting M; or, as an option, SBB competitive
// sharing over the same points.
// Champions: seed 001's protocol at the last generation of a level: the host that solved
// the largest share of the training points (then higher fitness, then smaller id),
// reporting decisions from hanging and the share of the 100 generalisation starts solved.
#include <map>
#include <vector>

#include "evolve/arenas/acrobot_settings.hpp"
#include "evolve/training/arena.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/start_states.hpp"

namespace testbed::run {

class AcrobotArena final : public Arena {
 public:
  AcrobotArena(const acrobot::Params& params, const AcrobotFitness& fitness, std::uint64_t seed);
  const Task& task() const override { return task_; }
  Evaluation evaluate(const Contestants& who, int level, int generation, GamePool& pool) override;
  void after_selection(const std::vector<Id>& removed, int level, int generation) override;
  void start_level(int) override { outcomes_.clear(); }
  Json save() const override;
  void load(const Json& state, std::string_view source) override;
  bool reports_at(int generation) const override;
  Champion champion(const Contestants& who, int level, int generation, const Evaluation& evaluation,
                    GamePool& pool) const override;
  std::string champion_line(const Json& report, Id id, int level, int generation) const override;
  std::vector<std::string> measure_final(Champion& champion, const Contestants& who,
                                         Cluster* cluster) const override;

  const acrobot::Params& params() const { return task_.params(); }
  // Share of the training points (hanging included) this host solved; 0 when unknown.
  double solved_share(Id host) const;
  // Whether this individual played the training points (Sarsa learns from hanging only).
  bool played_points(Id host) const { return outcomes_.contains(host); }

 private:
  double eq2(Id host) const;

  acrobot::AcrobotTask task_;
  AcrobotFitness fitness_;
  std::uint64_t seed_;
  acrobot::PointPopulation points_;
  std::vector<std::uint64_t> point_ids_;  // parallel to points_; the hanging start is id 0
  std::uint64_t next_point_id_ = 1;
  std::map<Id, std::map<std::uint64_t, int>> outcomes_;  // host -> point id -> decisions
};

}  // namespace testbed::run
