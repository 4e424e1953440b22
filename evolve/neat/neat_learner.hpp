#pragma once
// NEAT under the training loop (specs/neat.md): every organism is scored by the arena
// (keepaway: mean duration over its games; acrobot: the point population and Eq. 2, as
// for SBB), the protocol runs on the evaluated population, then the epoch replaces it.
// One level only.
#include <memory>

#include "evolve/neat/params.hpp"
#include "evolve/neat/population.hpp"
#include "evolve/training/learner.hpp"
#include "sims/task.hpp"

namespace testbed::run {

class NeatLearner final : public Learner {
 public:
  NeatLearner(const neat::Params& params, const Task& task, std::uint64_t seed);
  void start() override;
  Json generation(GenerationContext& ctx) override;
  void save_policy(Id id, const std::filesystem::path& file, const Json& training) const override;
  Json save() const override;
  void load(const Json& state, std::string_view source) override;

 private:
  neat::Params params_;
  const Task& task_;
  std::uint64_t seed_;
  int inputs() const;
  int outputs() const;  // the network's inputs (the encoding may add two)
  std::unique_ptr<neat::Population> population_;
  std::vector<neat::Organism> evaluated_;  // the last evaluated generation, for champion files
};

}  // namespace testbed::run
