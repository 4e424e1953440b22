#pragma once
// Sarsa under the training loop: a "generation" is a block of learning episodes played
// one after another by the same learners (online learning cannot be spread over threads
// without changing its result); then the champion protocol plays the value function
// frozen and greedy. One level. With a convergence test (the acrobot, seed 001) the run
// ends once the expected return (Q of the first action) and the received return differ
// by less than the tolerance for that many consecutive episodes.
#include <memory>

#include "evolve/sarsa/sarsa_model.hpp"
#include "evolve/training/learner.hpp"
#include "sims/task.hpp"

namespace testbed::run {

class SarsaLearner final : public Learner {
 public:
  struct Convergence {
    double tolerance = 0.1;
    int episodes = 0;  // 0: no test
  };
  // The run also ends once the learning episodes add up to this many simulated hours.
  struct Limits {
    double max_hours = 0.0;  // 0: no limit
  };
  // `agents`: the keepers (1 for the acrobot).
  SarsaLearner(const sarsa::Params& params, sarsa::TileCoder coder, int agents,
               int episodes_per_generation, Convergence convergence, Limits limits,
               const Task& task, std::uint64_t seed);
  void start() override {}
  Json generation(GenerationContext& ctx) override;
  void save_policy(Id id, const std::filesystem::path& file, const Json& training) const override;
  Json save() const override;
  void load(const Json& state, std::string_view source) override;

 private:
  sarsa::Model model_;
  int episodes_;
  Convergence convergence_;
  long streak_ = 0;  // consecutive episodes within the tolerance
  long episodes_done_ = 0;
  long converged_after_ = 0;  // episodes to convergence, 0 while not converged
  Limits limits_;
  double simulated_s_ = 0.0;  // of all learning episodes so far
  const Task& task_;
  std::unique_ptr<Episode> episode_;
};

}  // namespace testbed::run
