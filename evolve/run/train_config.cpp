#include "evolve/run/train_config.hpp"

#include <algorithm>
#include <cmath>

#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/run/training_task.hpp"

namespace testbed::run {

std::string_view algorithm_name(Algorithm a) {
  return a == Algorithm::sbb ? "sbb" : a == Algorithm::neat ? "neat" : "sarsa";
}

namespace {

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
  if (t.task->read_sarsa_config) t.task->read_sarsa_config(c, t);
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
  t.task = &read_task(c);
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
  if (t.neat.sincos_inputs && !t.task->angle_inputs) {
    std::string for_tasks;
    for (const TrainingTask* task : training_tasks())
      if (task->angle_inputs)
        for_tasks +=
            (for_tasks.empty() ? "train.task = \"" : " or \"") + std::string(task->name) + "\"";
    throw ConfigError("neat.inputs = \"sincos\" is for " + for_tasks +
                      " (it encodes the two joint angles)");
  }
  if (t.algorithm == Algorithm::sarsa && t.task->sarsa_coding == nullptr)
    throw ConfigError("train.algorithm = \"sarsa\" does not train on train.task = \"" +
                      std::string(t.task->name) + "\" (allowed there: \"sbb\", \"neat\")");
  if (t.algorithm == Algorithm::sarsa)
    read_sarsa(c, t);
  else if (source == ConfigSource::run_directory)
    accept_default_sarsa_table(c, t);
  t.task->read_config(c, t);
  return t;
}

}  // namespace testbed::run
