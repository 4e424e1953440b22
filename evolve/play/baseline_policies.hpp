#pragma once
// The tasks' hand-written baselines behind the Policy interface.
#include "evolve/play/policy.hpp"
#include "sims/acrobot/baselines.hpp"
#include "sims/acrobot/state.hpp"
#include "sims/keepaway/baselines.hpp"

namespace testbed {

// Every action equally likely, whatever the observation.
class UniformRandomPolicy final : public Policy {
 public:
  UniformRandomPolicy(int num_actions, Rng rng)
      : n_(static_cast<std::uint64_t>(num_actions)), rng_(rng) {}
  std::string name() const override { return "uniform-random"; }
  int act(std::span<const double>) override { return static_cast<int>(rng_.below(n_)); }

 private:
  std::uint64_t n_;
  Rng rng_;
};

class AcrobotBaselinePolicy final : public Policy {
 public:
  AcrobotBaselinePolicy(acrobot::Baseline b, Rng rng) : baseline_(b), rng_(rng) {}
  std::string name() const override { return std::string(acrobot::kBaselines.name(baseline_)); }
  int act(std::span<const double> obs) override {
    return acrobot::baseline_action(baseline_, acrobot::State{obs[0], obs[1], obs[2], obs[3]},
                                    rng_);
  }

 private:
  acrobot::Baseline baseline_;
  Rng rng_;
};

class KeepawayBaselinePolicy final : public Policy {
 public:
  KeepawayBaselinePolicy(keepaway::Baseline b, const keepaway::Params& params, Rng rng)
      : baseline_(b), params_(params), rng_(rng) {}
  std::string name() const override { return std::string(keepaway::kBaselines.name(baseline_)); }
  int act(std::span<const double> obs) override {
    return keepaway::baseline_action(baseline_, obs, params_, rng_);
  }

 private:
  keepaway::Baseline baseline_;
  keepaway::Params params_;
  Rng rng_;
};

}  // namespace testbed
