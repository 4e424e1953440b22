#pragma once
// Fitness sharing. Keepaway: phenotypic sharing on failure states (seed 000 Eq. 1,
// specs/sbb.md 9.4) — a game's reward is divided by how much reward the other hosts
// earned in games that ended in a similar state. Acrobot (option): the original SBB
// competitive sharing over points (9.2).
#include <span>
#include <vector>

namespace testbed::sbb {

// One game of a host's history: its reward and its end state scaled to [0, 1] per
// variable (the caller scales and clamps).
struct Game {
  double reward = 0.0;
  std::vector<double> end_state;
};

struct SharingOptions {
  // dist = sqrt(mean squared difference) (default) or, Kelly's form, the mean squared
  // difference itself; either is clamped to [0, 1].
  bool squared_distance = false;
  // Adds the host's own game to its denominator, bounding each share by 1 (ablation).
  bool include_self = false;
  // Floor of the denominator: one cycle's reward (0.1 s) by default, so a failure state
  // no other host reaches earns a large but finite share.
  double floor = 0.1;
};

// s_i = (1/|H_i|) sum_{g in H_i} r(g) / max(floor, D_i(g)),
// D_i(g) = sum_{j != i, H_j non-empty} (1 - dist(e(g), e(g*_j))) r(g*_j), g*_j the game of
// H_j nearest to g. Hosts with an empty history get 0. Each host is computed on its
// own, in parallel over `threads`, so the result does not depend on the thread count.
std::vector<double> shared_fitness(const std::vector<std::span<const Game>>& histories,
                                   const SharingOptions& options, int threads);

// s_i = sum_k (G_ik / sum_j G_jk)^alpha over points k, G in [0, 1]; a point with zero
// denominator adds 0. `rewards[i][k]` is host i's scaled reward on point k.
std::vector<double> competitive_fitness(const std::vector<std::vector<double>>& rewards,
                                        double alpha);

}  // namespace testbed::sbb
