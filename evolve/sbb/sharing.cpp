#include "evolve/sbb/sharing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/parallel.hpp"

namespace testbed::sbb {

namespace {

struct Nearest {
  double ss;
  std::size_t game;
};

// For games a (rows) and b (columns) of two hosts, the nearest game of the other host for
// every game of each, by squared distance. Strict < keeps the first nearest game in
// either direction, as a plain scan would. `Dims` > 0 fixes the state size at compile
// time (the common team sizes), 0 reads it from `dims`.
template <std::size_t Dims>
void nearest_kernel(const std::vector<double>& a, const std::vector<double>& b, std::size_t dims,
                    std::vector<Nearest>& row, std::vector<Nearest>& col) {
  const std::size_t n = Dims > 0 ? Dims : dims;
  const double* sa = a.data();
  const double* sb = b.data();
  Nearest* c = col.data();
  for (std::size_t g = 0; g < row.size(); ++g) {
    const double* e = sa + g * n;
    Nearest best = row[g];
    for (std::size_t k = 0; k < col.size(); ++k) {
      const double* f = sb + k * n;
      double ss = 0.0;
      for (std::size_t v = 0; v < n; ++v) ss += (e[v] - f[v]) * (e[v] - f[v]);
      if (ss < best.ss) best = Nearest{ss, k};
      if (ss < c[k].ss) c[k] = Nearest{ss, g};
    }
    row[g] = best;
  }
}

void nearest_pair(const std::vector<double>& a, const std::vector<double>& b, std::size_t dims,
                  std::vector<Nearest>& row, std::vector<Nearest>& col) {
  switch (dims) {  // 2K - 1 for 2 to 5 keepers
    case 3:
      return nearest_kernel<3>(a, b, dims, row, col);
    case 5:
      return nearest_kernel<5>(a, b, dims, row, col);
    case 7:
      return nearest_kernel<7>(a, b, dims, row, col);
    case 9:
      return nearest_kernel<9>(a, b, dims, row, col);
    default:
      return nearest_kernel<0>(a, b, dims, row, col);
  }
}

}  // namespace

std::vector<double> shared_fitness(const std::vector<std::span<const Game>>& histories,
                                   const SharingOptions& options, int threads) {
  const std::size_t hosts = histories.size();
  std::size_t dims = 0;
  for (const auto& h : histories)
    if (!h.empty()) dims = h.front().end_state.size();
  // Flat copies: the inner loop then walks contiguous memory.
  std::vector<std::vector<double>> states(hosts), rewards(hosts);
  for (std::size_t j = 0; j < hosts; ++j)
    for (const Game& g : histories[j]) {
      if (g.end_state.size() != dims)
        throw std::invalid_argument("shared_fitness: end states of different sizes");
      states[j].insert(states[j].end(), g.end_state.begin(), g.end_state.end());
      rewards[j].push_back(g.reward);
    }
  const double inv_dims = dims > 0 ? 1.0 / static_cast<double>(dims) : 0.0;
  // nearest[i][j][g]: over host j's games, the smallest squared distance to game g of
  // host i and where it is. A pair (i, j) is computed once, filling both directions
  // (the squared distances are the same either way, so this halves the work without
  // changing a bit); pairs are spread over the threads, each writing only its own slots.
  std::vector<std::vector<std::vector<Nearest>>> nearest(hosts,
                                                         std::vector<std::vector<Nearest>>(hosts));
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < hosts; ++i)
    for (std::size_t j = i + 1; j < hosts; ++j)
      if (!rewards[i].empty() && !rewards[j].empty()) pairs.emplace_back(i, j);
  parallel_for(pairs.size(), threads, [&](std::size_t p, int) {
    const auto [i, j] = pairs[p];
    auto& row = nearest[i][j];
    auto& col = nearest[j][i];
    row.assign(rewards[i].size(), Nearest{std::numeric_limits<double>::infinity(), 0});
    col.assign(rewards[j].size(), Nearest{std::numeric_limits<double>::infinity(), 0});
    nearest_pair(states[i], states[j], dims, row, col);
  });
  std::vector<double> shared(hosts, 0.0);
  parallel_for(hosts, threads, [&](std::size_t i, int) {
    const std::size_t games = rewards[i].size();
    if (games == 0) return;
    double sum = 0.0;
    for (std::size_t g = 0; g < games; ++g) {
      double denominator = options.include_self ? rewards[i][g] : 0.0;
      for (std::size_t j = 0; j < hosts; ++j) {
        if (j == i || rewards[j].empty()) continue;
        const Nearest& n = nearest[i][j][g];
        const double mean_sq = n.ss * inv_dims;
        const double dist =
            std::clamp(options.squared_distance ? mean_sq : std::sqrt(mean_sq), 0.0, 1.0);
        denominator += (1.0 - dist) * rewards[j][n.game];
      }
      sum += rewards[i][g] / std::max(options.floor, denominator);
    }
    shared[i] = sum / static_cast<double>(games);
  });
  return shared;
}

std::vector<double> competitive_fitness(const std::vector<std::vector<double>>& rewards,
                                        double alpha) {
  const std::size_t hosts = rewards.size();
  const std::size_t points = hosts > 0 ? rewards.front().size() : 0;
  std::vector<double> total(points, 0.0), fitness(hosts, 0.0);
  for (const auto& r : rewards) {
    if (r.size() != points)
      throw std::invalid_argument("competitive_fitness: hosts scored on different points");
    for (std::size_t k = 0; k < points; ++k) total[k] += r[k];
  }
  for (std::size_t i = 0; i < hosts; ++i)
    for (std::size_t k = 0; k < points; ++k)
      if (total[k] > 0.0) fitness[i] += std::pow(rewards[i][k] / total[k], alpha);
  return fitness;
}

}  // namespace testbed::sbb
