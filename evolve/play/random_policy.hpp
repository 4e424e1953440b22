#pragma once
// Every action equally likely, whatever the observation (SBB seeds its bid-profile archive
// with it).
#include <cstdint>
#include <span>
#include <string>

#include "core/rng.hpp"
#include "evolve/play/policy.hpp"

namespace testbed {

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

}  // namespace testbed
