#include "evolve/run/learner_factory.hpp"

#include "core/math.hpp"
#include "evolve/run/neat_learner.hpp"
#include "evolve/run/sarsa_learner.hpp"
#include "evolve/run/sbb_learner.hpp"
#include "sims/keepaway/state_vars.hpp"

namespace testbed::run {

namespace {

// Sutton & Barto (1998) section 11.3, as we recall it (not re-checked against the book;
// README): 48 tilings, each dimension cut into 6 intervals over its range (angles 2 pi,
// rates 8 pi and 18 pi, the velocity limits): 12 tilings of all four variables, 3 of
// each triple, 2 of each pair, 3 of each single variable.
sarsa::TileCoder acrobot_tile_coder(const acrobot::Params& p, int memory_bits) {
  const double width[4] = {2 * kPi / 6, 2 * kPi / 6, 2 * p.model.max_dtheta1 / 6,
                           2 * p.model.max_dtheta2 / 6};
  std::vector<sarsa::TilingGroup> groups;
  auto add = [&](std::vector<int> vars, int tilings) {
    std::vector<double> w;
    for (int v : vars) w.push_back(width[v]);
    groups.push_back(sarsa::TilingGroup{std::move(vars), tilings, std::move(w)});
  };
  add({0, 1, 2, 3}, 12);
  for (int skip = 0; skip < 4; ++skip) {
    std::vector<int> triple;
    for (int v = 0; v < 4; ++v)
      if (v != skip) triple.push_back(v);
    add(triple, 3);
  }
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) add({a, b}, 2);
  for (int v = 0; v < 4; ++v) add({v}, 3);
  return sarsa::TileCoder(std::move(groups), memory_bits);
}

}  // namespace

std::unique_ptr<Learner> make_learner(const TrainConfig& c, const Task& task) {
  if (c.algorithm == Algorithm::neat) return std::make_unique<NeatLearner>(c.neat, task, c.seed);
  if (c.algorithm == Algorithm::sarsa && c.task == TaskKind::acrobot)
    return std::make_unique<SarsaLearner>(
        c.sarsa, acrobot_tile_coder(c.acrobot, c.sarsa.memory_bits), 1, c.sarsa_episodes,
        SarsaLearner::Convergence{c.sarsa_converge_tolerance, c.sarsa_converge_episodes},
        SarsaLearner::Limits{c.sarsa_max_hours}, task, c.seed);
  if (c.algorithm == Algorithm::sarsa)
    return std::make_unique<SarsaLearner>(
        c.sarsa,
        sarsa::TileCoder::one_dimensional(keepaway::tile_widths(c.keepaway), c.sarsa.tilings,
                                          c.sarsa.memory_bits),
        c.keepaway.keepers, c.sarsa_episodes, SarsaLearner::Convergence{},
        SarsaLearner::Limits{c.sarsa_max_hours}, task, c.seed);
  return std::make_unique<SbbLearner>(c.sbb, task, c.seed);
}

}  // namespace testbed::run
