#pragma once
// The acrobot's hand-written baselines (sims/acrobot/baselines.hpp) behind the Policy
// interface.
#include <span>
#include <string>

#include "core/rng.hpp"
#include "evolve/play/policy.hpp"
#include "sims/acrobot/baselines.hpp"
#include "sims/acrobot/state.hpp"

namespace testbed {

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

}  // namespace testbed
