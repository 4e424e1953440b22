#pragma once
// Sarsa under the training loop: a "generation" is a block of learning episodes played
// one after another by the same learning keepers (online learning cannot be spread over
// threads without changing its result); then the champion protocol plays the value
// function frozen and greedy. Keepaway only; one level.
#include <memory>

#include "evolve/run/learner.hpp"
#include "evolve/sarsa/sarsa_model.hpp"
#include "sims/task.hpp"

namespace testbed::run {

class SarsaLearner final : public Learner {
 public:
  // `widths`: the tile width of each state variable; `agents`: the keepers.
  SarsaLearner(const sarsa::Params& params, std::vector<double> widths, int agents, int episodes_per_generation,
               const Task& task, std::uint64_t seed);
  void start() override {}
  Json generation(GenerationContext& ctx) override;
  void next_level() override;
  void save_policy(Id id, const std::filesystem::path& file, const Json& training) const override;
  Json save() const override;
  void load(const Json& state, std::string_view source) override;

 private:
  sarsa::Model model_;
  int episodes_;
  const Task& task_;
  std::unique_ptr<Episode> episode_;
};

}  // namespace testbed::run
