#pragma once
// Everything a training run reads from its config: the task and its parameters, the
// learner and its parameters, the fitness scheme, the champion protocol and the run's
// length. Keys: train.*, the learner's own section (its registration,
// training_learner.hpp: sbb.*, neat.*, sarsa.*, ...; `testbed learners` lists them), and
// the keys its task reads (training_task.hpp; keepaway.*, fitness.*, protocol.*:
// keepaway_settings.hpp; acrobot.*, fitness.*: acrobot_settings.hpp; doublepole.*).
#include <any>
#include <cstdint>
#include <string>

namespace testbed {
class ConfigReader;
}

namespace testbed::run {

struct TrainingTask;
struct TrainingLearner;

struct TrainConfig {
  const TrainingTask* task = nullptr;        // set by read_train_config; never null after it
  const TrainingLearner* learner = nullptr;  // train.algorithm's; likewise
  std::uint64_t seed = 1;
  int levels = 2;
  int generations = 250;  // per level
  int checkpoint_every = 1;
  std::int64_t decision_budget = 1000000000;  // seed 001: 10^9 decisions
  // Training games (evaluations x games each): the generation that reaches it is the last;
  // 0, no limit. For protocols that match learners' budgets in games whatever their
  // population (CMA-ES's IPOP restarts double it).
  std::int64_t game_budget = 0;
  // The learner's own settings, as its read_config stores them (sbb::Params,
  // neat::Params, SarsaSettings, ...). learner_params<S>() throws std::bad_any_cast for
  // another type.
  std::any learner_settings;
  // The task's own settings, as its read_config (training_task.hpp) stores them: its
  // Params and the fitness and protocol keys it reads (KeepawaySettings, AcrobotSettings,
  // doublepole::Params). settings<S>() throws std::bad_any_cast for another type.
  std::any task_settings;
  template <class S>
  const S& settings() const {
    return std::any_cast<const S&>(task_settings);
  }
  template <class S>
  const S& learner_params() const {
    return std::any_cast<const S&>(learner_settings);
  }
};

// Where a config comes from: a user's file (with --set), or a run directory's saved
// config.toml, which may carry tables older builds wrote (see accept_default_tables).
enum class ConfigSource { user, run_directory };

// Reads and validates every key (ConfigError names the key and what is allowed); the
// caller calls finish() to reject unknown keys.
TrainConfig read_train_config(ConfigReader& config, ConfigSource source = ConfigSource::user);

}  // namespace testbed::run
