#include "evolve/run/train_config.hpp"

#include <algorithm>
#include <cmath>

#include "core/config.hpp"
#include "core/error.hpp"

namespace testbed::run {

std::string_view task_name(TaskKind t) { return t == TaskKind::keepaway ? "keepaway" : "acrobot"; }
std::string_view algorithm_name(Algorithm a) {
  return a == Algorithm::sbb ? "sbb" : a == Algorithm::neat ? "neat" : "sarsa";
}

namespace {

// NEAT shares fitness within its species; the keepaway sharing keys are SBB's.
void read_keepaway_fitness(ConfigReader& c, KeepawayFitness& f, bool sharing_keys) {
  f.games = static_cast<int>(c.integer("fitness.games", f.games, 1, 100000));
  f.history = static_cast<int>(c.integer("fitness.history", f.history, 1, 1000000));
  if (f.history < f.games)
    throw ConfigError("fitness.history = " + std::to_string(f.history) +
                      " must be at least fitness.games = " + std::to_string(f.games));
  f.sliding = c.choice("fitness.history_mode", "sliding", {"sliding", "fill"}) == "sliding";
  f.sharing = sharing_keys && c.boolean("fitness.sharing", f.sharing);
  if (!sharing_keys) return;
  f.share.squared_distance =
      c.choice("fitness.sharing_distance", "rms", {"rms", "squared"}) == "squared";
  f.share.include_self = c.boolean("fitness.share_include_self", f.share.include_self);
  f.share.floor = c.real("fitness.share_floor_s", f.share.floor, 1e-9, 1e9);
}

void read_acrobot_fitness(ConfigReader& c, AcrobotFitness& f) {
  f.points = static_cast<int>(c.integer("fitness.points", f.points, 1, 100000));
  f.point_gap = static_cast<int>(c.integer("fitness.point_gap", f.point_gap, 0, 100000));
  if (f.point_gap > f.points)
    throw ConfigError("fitness.point_gap = " + std::to_string(f.point_gap) +
                      " must be at most fitness.points = " + std::to_string(f.points));
  f.competitive = c.choice("fitness.scheme", "eq2", {"eq2", "competitive"}) == "competitive";
  f.alpha = c.real("fitness.alpha", f.alpha, 0.0, 100.0);
}

// The framework learner's defaults ([FW] LinearSarsaAgent.cc; specs/keepaway.md 7).
void read_sarsa(ConfigReader& c, TrainConfig& t) {
  sarsa::Params& p = t.sarsa;
  p.alpha = c.real("sarsa.alpha", p.alpha, 1e-9, 100.0);
  p.gamma = c.real("sarsa.gamma", p.gamma, 0.0, 1.0);
  p.lambda = c.real("sarsa.lambda", p.lambda, 0.0, 1.0);
  p.epsilon = c.real("sarsa.epsilon", p.epsilon, 0.0, 1.0);
  p.tilings = static_cast<int>(c.integer("sarsa.tilings", p.tilings, 1, 4096));
  p.memory_bits = static_cast<int>(c.integer("sarsa.memory_bits", p.memory_bits, 4, 26));
  p.shared = c.boolean("sarsa.shared", p.shared);
  t.sarsa_episodes =
      static_cast<int>(c.integer("sarsa.episodes_per_generation", t.sarsa_episodes, 1, 100000000));
  t.sarsa_max_hours = c.real("sarsa.max_simulated_hours", t.sarsa_max_hours, 0.0, 1e9);
  if (t.task == TaskKind::acrobot) {
    t.sarsa_converge_tolerance =
        c.real("sarsa.converge_tolerance", t.sarsa_converge_tolerance, 0.0, 1e9);
    t.sarsa_converge_episodes = static_cast<int>(
        c.integer("sarsa.converge_episodes", t.sarsa_converge_episodes, 1, 100000000));
  }
}

// Run directories written before this check carry a [sarsa] table whatever the algorithm
// (it was read for every one and ignored but by Sarsa). Accepted there when every value is
// Sarsa's default, so those runs still resume; in a user's config it is an error.
void accept_default_sarsa_table(ConfigReader& c, const TrainConfig& t) {
  ConfigReader scratch_reader(c.config());
  TrainConfig scratch;
  scratch.task = t.task;
  read_sarsa(scratch_reader, scratch);
  const TrainConfig defaults;
  const bool all_default = scratch.sarsa == defaults.sarsa &&
                           scratch.sarsa_episodes == defaults.sarsa_episodes &&
                           scratch.sarsa_max_hours == defaults.sarsa_max_hours &&
                           scratch.sarsa_converge_tolerance == defaults.sarsa_converge_tolerance &&
                           scratch.sarsa_converge_episodes == defaults.sarsa_converge_episodes;
  for (const auto& entry : scratch_reader.resolved()) {
    const std::string& key = entry.first;
    if (c.given(key) && !all_default)
      throw ConfigError(key + " is a Sarsa key, but train.algorithm = \"" +
                        std::string(algorithm_name(t.algorithm)) +
                        "\" (this run directory's [sarsa] table is not Sarsa's defaults)");
  }
}

}  // namespace

TrainConfig read_train_config(ConfigReader& c, ConfigSource source) {
  TrainConfig t;
  t.task = c.choice("train.task", "keepaway", {"keepaway", "acrobot"}) == "keepaway"
               ? TaskKind::keepaway
               : TaskKind::acrobot;
  t.seed = static_cast<std::uint64_t>(
      c.integer("train.seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  const std::string algorithm = c.choice("train.algorithm", "sbb", {"sbb", "neat", "sarsa"});
  t.algorithm = algorithm == "sbb"    ? Algorithm::sbb
                : algorithm == "neat" ? Algorithm::neat
                                      : Algorithm::sarsa;

  const bool sbb = t.algorithm == Algorithm::sbb;
  t.levels = static_cast<int>(c.integer("train.levels", sbb ? 2 : 1, 1, sbb ? 2 : 1));
  t.generations = static_cast<int>(c.integer("train.generations", t.generations, 1, 1000000));
  t.checkpoint_every =
      static_cast<int>(c.integer("train.checkpoint_every", t.checkpoint_every, 1, 1000000));
  t.decision_budget = c.integer("train.decision_budget", t.decision_budget, 1,
                                std::numeric_limits<std::int64_t>::max());
  if (sbb)
    t.sbb = sbb::read_params(c);
  else if (t.algorithm == Algorithm::neat)
    t.neat = neat::read_params(c);
  if (t.neat.sincos_inputs && t.task != TaskKind::acrobot)
    throw ConfigError(
        "neat.inputs = \"sincos\" is for train.task = \"acrobot\" (it encodes the two joint "
        "angles)");
  if (t.algorithm == Algorithm::sarsa)
    read_sarsa(c, t);
  else if (source == ConfigSource::run_directory)
    accept_default_sarsa_table(c, t);
  if (t.task == TaskKind::keepaway) {
    t.keepaway = keepaway::read_params(c);
    if (t.algorithm != Algorithm::sarsa) read_keepaway_fitness(c, t.keepaway_fitness, sbb);
    t.protocol.report_at = c.reals("protocol.report_at", t.protocol.report_at, 1, 1000000, 0);
    for (double g : t.protocol.report_at)
      if (g != std::floor(g))
        throw ConfigError("protocol.report_at: generations must be whole numbers");
    t.protocol.host_games =
        static_cast<int>(c.integer("protocol.host_games", t.protocol.host_games, 1, 1000000));
    t.protocol.test_games =
        static_cast<int>(c.integer("protocol.test_games", t.protocol.test_games, 1, 100000000));
    t.protocol.other_fields = c.reals("protocol.other_fields", t.protocol.other_fields, 5, 100, 0);
  } else {
    t.acrobot = acrobot::read_params(c);
    // Sarsa learns from hanging alone (S&B); the point population is for the evolvers.
    if (t.algorithm != Algorithm::sarsa) read_acrobot_fitness(c, t.acrobot_fitness);
  }
  return t;
}

}  // namespace testbed::run
