// The acrobot's registration for training: its keys, arena and Sarsa coding.
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/math.hpp"
#include "evolve/arenas/acrobot_arena.hpp"
#include "evolve/sarsa/sarsa_settings.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed::run {

namespace {

void read_fitness(ConfigReader& c, AcrobotFitness& f) {
  f.points = static_cast<int>(c.integer("fitness.points", f.points, 0, 100000));
  f.point_gap = static_cast<int>(c.integer("fitness.point_gap", f.point_gap, 0, 100000));
  if (f.point_gap > f.points)
    throw ConfigError("fitness.point_gap = " + std::to_string(f.point_gap) +
                      " must be at most fitness.points = " + std::to_string(f.points));
  f.competitive = c.choice("fitness.scheme", "eq2", {"eq2", "competitive"}) == "competitive";
  f.alpha = c.real("fitness.alpha", f.alpha, 0.0, 100.0);
}

void read_config(ConfigReader& c, TrainConfig& t) {
  AcrobotSettings s;
  s.params = acrobot::read_params(c);
  // Sarsa learns from hanging alone (S&B); the point population is for the evolvers.
  if (t.learner->scored_population) read_fitness(c, s.fitness);
  t.task_settings = std::move(s);
}

// Seed 001's convergence test: |expected - received return| within a tolerance for a
// number of consecutive episodes.
void read_sarsa_config(ConfigReader& c, SarsaSettings& s) {
  s.converge_tolerance = c.real("sarsa.converge_tolerance", s.converge_tolerance, 0.0, 1e9);
  s.converge_episodes = static_cast<int>(
      c.integer("sarsa.converge_episodes", s.converge_episodes, 1, 100000000));
}

std::unique_ptr<Arena> make_arena(const TrainConfig& t, int) {
  const auto& s = t.settings<AcrobotSettings>();
  return std::make_unique<AcrobotArena>(s.params, s.fitness, t.seed);
}

// Sutton & Barto (1998) section 11.3, as we recall it (not re-checked against the book;
// README): 48 tilings, each dimension cut into 6 intervals over its range (angles 2 pi,
// rates 8 pi and 18 pi, the velocity limits): 12 tilings of all four variables, 3 of
// each triple, 2 of each pair, 3 of each single variable.
sarsa::TileCoder tile_coder(const acrobot::Params& p, int memory_bits) {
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

SarsaCoding sarsa_coding(const TrainConfig& t, const SarsaSettings& s) {
  return SarsaCoding{tile_coder(t.settings<AcrobotSettings>().params, s.params.memory_bits), 1,
                     SarsaLearner::Convergence{s.converge_tolerance, s.converge_episodes}};
}

}  // namespace

// The protocol keys (protocol.*, an experiment's tests.*) are keepaway's: none here.
const TrainingTask kAcrobotTraining{.name = "acrobot",
                                    .id = kAcrobotTaskId,
                                    .angle_inputs = true,
                                    .read_config = read_config,
                                    .read_sarsa_config = read_sarsa_config,
                                    .make_arena = make_arena,
                                    .sarsa_coding = sarsa_coding};

}  // namespace testbed::run
