#include "sims/acrobot/start_states.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace testbed::acrobot {

std::vector<State> generalisation_starts() {
  std::vector<State> starts;
  starts.reserve(100);
  for (int k = -50; k <= 50; ++k) {
    if (k == 0) continue;
    starts.push_back(State{k * kPi / 100.0, 0.0, 0.0, 0.0});
  }
  return starts;
}

PointPopulation::PointPopulation(int size, Rng& rng) {
  if (size < 0) throw std::invalid_argument("point population size must not be negative");
  points_.reserve(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) points_.push_back(draw(rng));
}

State PointPopulation::draw(Rng& rng) {
  return State{wrap_angle(rng.uniform(0.0, kTwoPi)), 0.0, 0.0, 0.0};
}

std::vector<int> PointPopulation::replace(int gap, Rng& rng) {
  const int n = static_cast<int>(points_.size());
  if (gap < 0 || gap > n) throw std::invalid_argument("point gap must be in [0, population size]");
  // Partial Fisher-Yates: the first `gap` entries become a uniform sample without
  // replacement.
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  for (int i = 0; i < gap; ++i) {
    const int j = i + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - i)));
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
  }
  std::vector<int> chosen(order.begin(), order.begin() + gap);
  std::sort(chosen.begin(), chosen.end());
  for (int i : chosen) points_[static_cast<std::size_t>(i)] = draw(rng);
  return chosen;
}

}  // namespace testbed::acrobot
