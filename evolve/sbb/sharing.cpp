#include "evolve/sbb/sharing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/parallel.hpp"

namespace testbed::sbb {

std::vector<double> shared_fitness(const std::vector<std::span<const Game>>& histories, const SharingOptions& options,
                                   int threads) {
  const std::size_t hosts = histories.size();
  std::size_t dims = 0;
  for (const auto& h : histories)
    if (!h.empty()) dims = h.front().end_state.size();
  // Flat copies: the inner loop then walks contiguous memory.
  std::vector<std::vector<double>> states(hosts), rewards(hosts);
  for (std::size_t j = 0; j < hosts; ++j)
    for (const Game& g : histories[j]) {
      if (g.end_state.size() != dims) throw std::invalid_argument("shared_fitness: end states of different sizes");
      states[j].insert(states[j].end(), g.end_state.begin(), g.end_state.end());
      rewards[j].push_back(g.reward);
    }
  const double inv_dims = dims > 0 ? 1.0 / static_cast<double>(dims) : 0.0;
  std::vector<double> shared(hosts, 0.0);
  parallel_for(hosts, threads, [&](std::size_t i, int) {
    const std::size_t games = rewards[i].size();
    if (games == 0) return;
    double sum = 0.0;
    for (std::size_t g = 0; g < games; ++g) {
      const double* e = &states[i][g * dims];
      double denominator = options.include_self ? rewards[i][g] : 0.0;
      for (std::size_t j = 0; j < hosts; ++j) {
        if (j == i || rewards[j].empty()) continue;
        double best = std::numeric_limits<double>::infinity();
        std::size_t nearest = 0;
        for (std::size_t k = 0; k < rewards[j].size(); ++k) {
          const double* f = &states[j][k * dims];
          double ss = 0.0;
          for (std::size_t v = 0; v < dims; ++v) ss += (e[v] - f[v]) * (e[v] - f[v]);
          if (ss < best) {
            best = ss;
            nearest = k;
          }
        }
        const double mean_sq = best * inv_dims;
        const double dist = std::clamp(options.squared_distance ? mean_sq : std::sqrt(mean_sq), 0.0, 1.0);
        denominator += (1.0 - dist) * rewards[j][nearest];
      }
      sum += rewards[i][g] / std::max(options.floor, denominator);
    }
    shared[i] = sum / static_cast<double>(games);
  });
  return shared;
}

std::vector<double> competitive_fitness(const std::vector<std::vector<double>>& rewards, double alpha) {
  const std::size_t hosts = rewards.size();
  const std::size_t points = hosts > 0 ? rewards.front().size() : 0;
  std::vector<double> total(points, 0.0), fitness(hosts, 0.0);
  for (const auto& r : rewards) {
    if (r.size() != points) throw std::invalid_argument("competitive_fitness: hosts scored on different points");
    for (std::size_t k = 0; k < points; ++k) total[k] += r[k];
  }
  for (std::size_t i = 0; i < hosts; ++i)
    for (std::size_t k = 0; k < points; ++k)
      if (total[k] > 0.0) fitness[i] += std::pow(rewards[i][k] / total[k], alpha);
  return fitness;
}

}  // namespace testbed::sbb
