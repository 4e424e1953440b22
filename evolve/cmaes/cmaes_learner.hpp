#pragma once
// CMA-ES neuroevolution under the training loop (CMA-NeuroES, Heidrich-Meisner & Igel
// 2009): each generation samples lambda weight vectors of a fixed network (network.hpp),
// the arena scores them as it scores NEAT's genomes (keepaway: mean duration over its
// games; the acrobot: its point population and Eq. 2; the double pole: decisions
// balanced), CMA-ES (cmaes.hpp) takes their negated scores, and the protocol runs on
// them. With IPOP restarts (Auger & Hansen 2005, CEC), a run whose strategy has stopped
// (CmaEs::stop_reason) starts again from a fresh mean with lambda doubled. One level.
#include <memory>
#include <optional>

#include "evolve/cmaes/cmaes.hpp"
#include "evolve/cmaes/network.hpp"
#include "evolve/training/learner.hpp"
#include "sims/task.hpp"

namespace testbed::run {

struct CmaEsSettings {
  int hidden = 0;  // hidden tanh units (0: a linear policy)
  bool recurrent = false;
  cmaes::Decoding decoding = cmaes::Decoding::argmax;
  double sigma0 = 1.0;      // the initial step size
  double init_range = 0.0;  // the initial mean, uniform in [-init_range, init_range]^n
  int lambda = 0;           // 0: Hansen's 4 + floor(3 ln n)
  bool ipop = true;         // restart with lambda doubled when a run stops
  int max_restarts = 9;
};

class CmaEsLearner final : public Learner {
 public:
  CmaEsLearner(const CmaEsSettings& settings, const Task& task, std::uint64_t seed);
  void start() override;
  Json generation(GenerationContext& ctx) override;
  void save_policy(Id id, const std::filesystem::path& file, const Json& training) const override;
  Json save() const override;
  void load(const Json& state, std::string_view source) override;

 private:
  // A fresh strategy for restart `restart` (0: the run's start).
  cmaes::CmaEs fresh(int restart) const;

  CmaEsSettings settings_;
  const Task& task_;
  std::uint64_t seed_;
  cmaes::Shape shape_;
  std::optional<cmaes::CmaEs> es_;
  int restarts_ = 0;
  Id next_id_ = 1;                      // ids of sampled networks, never reused
  std::vector<Id> ids_;                 // of the generation being evaluated
  std::vector<cmaes::Network> networks_;
};

}  // namespace testbed::run
