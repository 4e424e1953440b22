#pragma once
// Everything a training run reads from its config: the task and its parameters, the
// algorithm and its parameters, the fitness scheme, the champion protocol and the run's
// length. Keys: train.*, sbb.* (evolve/sbb/params.hpp), neat.* (evolve/neat/params.hpp) or
// sarsa.*, and the keys its task reads (training_task.hpp; keepaway.*, fitness.*,
// protocol.*: keepaway_settings.hpp; acrobot.*, fitness.*: acrobot_settings.hpp;
// doublepole.*).
#include <any>
#include <cstdint>
#include <string>
#include <vector>

#include "evolve/neat/params.hpp"
#include "evolve/sarsa/linear_sarsa.hpp"
#include "evolve/sbb/params.hpp"

namespace testbed {
class ConfigReader;
}

namespace testbed::run {

struct TrainingTask;

enum class Algorithm { sbb, neat, sarsa };

struct TrainConfig {
  const TrainingTask* task = nullptr;  // set by read_train_config; never null after it
  Algorithm algorithm = Algorithm::sbb;
  std::uint64_t seed = 1;
  int levels = 2;
  int generations = 250;  // per level
  int checkpoint_every = 1;
  std::int64_t decision_budget = 1000000000;  // seed 001: 10^9 decisions
  sbb::Params sbb;
  neat::Params neat;
  sarsa::Params sarsa;
  int sarsa_episodes = 100;      // learning episodes per generation
  double sarsa_max_hours = 0.0;  // stop after this much simulated learning time (0: no limit)
  double sarsa_converge_tolerance = 0.1;  // acrobot (seed 001): |expected - received return|
  int sarsa_converge_episodes = 50;       // ... for this many consecutive episodes
  // The task's own settings, as its read_config (training_task.hpp) stores them: its
  // Params and the fitness and protocol keys it reads (KeepawaySettings, AcrobotSettings,
  // doublepole::Params). settings<S>() throws std::bad_any_cast for another type.
  std::any task_settings;
  template <class S>
  const S& settings() const {
    return std::any_cast<const S&>(task_settings);
  }
};

std::string_view algorithm_name(Algorithm a);

// Where a config comes from: a user's file (with --set), or a run directory's saved
// config.toml, which may carry tables older builds wrote (see accept_default_sarsa_table).
enum class ConfigSource { user, run_directory };

// Reads and validates every key (ConfigError names the key and what is allowed); the
// caller calls finish() to reject unknown keys.
TrainConfig read_train_config(ConfigReader& config, ConfigSource source = ConfigSource::user);

}  // namespace testbed::run
