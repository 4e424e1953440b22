#pragma once
// Start states of the seed protocol (spec section 4).
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "sims/acrobot/state.hpp"

namespace testbed::acrobot {

// Hanging straight down at rest (seed: theta1 = 1.5 pi).
inline State hanging() { return State{}; }

// The 100 generalisation starts: theta1 = k pi / 100 for k = -50..-1, 1..50 (seed 001
// Fig. 3: 50 equal increments on each side of hanging), theta2 and rates 0; ascending.
std::vector<State> generalisation_starts();
// Simulated time within which a generalisation start counts as solved (seed 001).
inline constexpr double kGeneralisationLimitS = 20.0;

// The training point population: `size` starts at rest with theta1 uniform on the full
// circle, theta2 = 0. The fixed hanging start is kept apart (it has its own term in the
// fitness), so it is never replaced. An empty population trains on hanging alone (seed 001's
// ablation: without the points there is "no basis for engaging the policy learners").
class PointPopulation {
 public:
  PointPopulation(int size, Rng& rng);
  // Points restored from a checkpoint.
  explicit PointPopulation(std::vector<State> points) : points_(std::move(points)) {}
  // Replaces `gap` distinct points, chosen with uniform probability, by fresh draws.
  // Returns the replaced indices in ascending order.
  std::vector<int> replace(int gap, Rng& rng);
  const std::vector<State>& points() const { return points_; }
  // One fresh point, as the population draws them.
  static State draw(Rng& rng);

 private:
  std::vector<State> points_;
};

}  // namespace testbed::acrobot
