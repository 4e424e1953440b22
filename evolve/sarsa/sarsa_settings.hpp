#pragma once
// Sarsa's training settings (sarsa.* keys; the task's own sarsa.* keys with them, e.g. the
// acrobot's convergence test), stored in TrainConfig::learner_settings.
#include "evolve/sarsa/linear_sarsa.hpp"
#include "evolve/sarsa/sarsa_learner.hpp"

namespace testbed::run {

struct SarsaSettings {
  sarsa::Params params;  // the framework learner's defaults ([FW] LinearSarsaAgent.cc)
  int episodes_per_generation = 100;
  double max_hours = 0.0;  // stop after this much simulated learning time (0: no limit)
  // Seed 001's test on the acrobot: |expected - received return| within the tolerance
  // for this many consecutive episodes (read by the task's read_sarsa_config).
  double converge_tolerance = 0.1;
  int converge_episodes = 50;
};

// How Sarsa meets a task (TrainingTask::sarsa_coding): the tile coding of its observation,
// how many agents share the value function (keepaway's keepers; 1 for one body) and when
// learning has converged.
struct SarsaCoding {
  sarsa::TileCoder coder;
  int agents = 1;
  SarsaLearner::Convergence convergence;
};

}  // namespace testbed::run
