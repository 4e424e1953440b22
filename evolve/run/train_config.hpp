#pragma once
// Everything a training run reads from its config: the task and its parameters, the
// algorithm and its parameters, the fitness scheme, the champion protocol and the run's
// length. Keys: train.*, sbb.* (evolve/sbb/params.hpp) or neat.* (evolve/neat/params.hpp),
// and the keys its task reads (training_task.hpp: keepaway.* or acrobot.*, fitness.*,
// protocol.*).
#include <cstdint>
#include <string>
#include <vector>

#include "evolve/neat/params.hpp"
#include "evolve/sarsa/linear_sarsa.hpp"
#include "evolve/sbb/params.hpp"
#include "evolve/sbb/sharing.hpp"
#include "sims/acrobot/params.hpp"
#include "sims/doublepole/params.hpp"
#include "sims/keepaway/params.hpp"

namespace testbed {
class ConfigReader;
}

namespace testbed::run {

struct TrainingTask;

enum class Algorithm { sbb, neat, sarsa };

struct KeepawayFitness {
  int games = 10;       // P: games per host per generation
  int history = 100;    // Phist
  bool sliding = true;  // history_mode: "sliding" (seed 000) or "fill" (Kelly's later code)
  bool sharing = true;  // phase 1 only; phase 2 uses the plain mean (seed 000)
  sbb::SharingOptions share;
};

struct AcrobotFitness {
  int points = 60;           // P, besides the fixed hanging start
  int point_gap = 10;        // Pgap, replaced per generation with uniform probability
  bool competitive = false;  // false: seed 001 Eq. 2; true: SBB competitive sharing
  double alpha = 1.0;
};

struct Protocol {
  std::vector<double> report_at{1, 125, 250};    // generations of each phase
  int host_games = 100;                          // every host, at a reporting point
  int test_games = 1000;                         // the best of them
  std::vector<double> other_fields{15, 25, 30};  // final champion, no retraining
};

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
  keepaway::Params keepaway;
  acrobot::Params acrobot;
  doublepole::Params doublepole;
  KeepawayFitness keepaway_fitness;
  AcrobotFitness acrobot_fitness;
  Protocol protocol;
};

std::string_view algorithm_name(Algorithm a);

// Where a config comes from: a user's file (with --set), or a run directory's saved
// config.toml, which may carry tables older builds wrote (see accept_default_sarsa_table).
enum class ConfigSource { user, run_directory };

// Reads and validates every key (ConfigError names the key and what is allowed); the
// caller calls finish() to reject unknown keys.
TrainConfig read_train_config(ConfigReader& config, ConfigSource source = ConfigSource::user);

}  // namespace testbed::run
