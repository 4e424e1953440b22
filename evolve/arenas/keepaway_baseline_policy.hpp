#pragma once
// Keepaway's baseline keepers (sims/keepaway/baselines.hpp) behind the Policy interface.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "core/rng.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "evolve/play/policy.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/params.hpp"

namespace testbed {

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

// The baseline's policy for episode i of a batch, on the stream (seed, i, 1).
inline PolicyFactory keepaway_baseline_factory(keepaway::Baseline baseline,
                                               const keepaway::Params& params,
                                               std::uint64_t seed) {
  return [baseline, params, seed](std::size_t i) -> std::unique_ptr<Policy> {
    return std::make_unique<KeepawayBaselinePolicy>(baseline, params, Rng::stream(seed, {i, 1}));
  };
}

}  // namespace testbed
