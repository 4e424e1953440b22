#pragma once
// SBB under the training loop (specs/sbb.md section 5): breed to H, evaluate, select,
// report, let the arena forget the removed, prune, collect garbage; at a level's end the
// survivors become the frozen library of the next level.
#include <memory>

#include "evolve/sbb/model.hpp"
#include "evolve/sbb/params.hpp"
#include "evolve/sbb/profiles.hpp"
#include "evolve/sbb/team.hpp"
#include "evolve/training/learner.hpp"
#include "sims/task.hpp"

namespace testbed::run {

class SbbLearner final : public Learner {
 public:
  SbbLearner(const sbb::Params& params, const Task& task, std::uint64_t seed);
  void start() override;
  Json generation(GenerationContext& ctx) override;
  void next_level() override;
  void save_policy(Id id, const std::filesystem::path& file, const Json& training) const override;
  Json save() const override;
  void load(const Json& state, std::string_view source) override;

 private:
  void compile_libraries();
  void sample_archive(const Evaluation& e, const GenerationContext& ctx);

  sbb::Params params_;
  const Task& task_;
  std::uint64_t seed_;
  int level_ = 0;
  sbb::IdCounters ids_;
  std::vector<sbb::Population> libraries_;
  sbb::Population population_;
  sbb::ProfileArchive archive_;
  std::vector<std::vector<sbb::Team>> compiled_;  // libraries_, compiled
};

}  // namespace testbed::run
