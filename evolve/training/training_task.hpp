#pragma once
// What a task brings to training, defined once per task beside its arena
// (<task>_training.cpp) for the task's line in trajectory/task_list.hpp: its config keys,
// its arena (which plays the games, scores and names champions), and how Sarsa codes its
// observation. The trainer, the config reader, the learners and the experiment planner
// reach a task only through this, so none of them compares task names. How to
// add a task: docs/architecture.md.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/registry.hpp"
#include "evolve/training/arena.hpp"
#include "trajectory/task_list.hpp"

namespace testbed {
class Config;
class ConfigReader;
}  // namespace testbed

namespace testbed::run {

struct TrainConfig;
struct ExperimentTests;
// Sarsa's hooks (evolve/sarsa/sarsa_settings.hpp): only a task that codes its observation
// for Sarsa defines them, above the learners.
struct SarsaSettings;
struct SarsaCoding;

struct TrainingTask {
  std::string_view name;  // the value of train.task, and the prefix of the task's own keys
  std::string_view id;    // the versioned task id (trajectory/task_ids.hpp)
  // Whether the observation is joint angles that neat.inputs = "sincos" may encode.
  bool angle_inputs = false;
  // Reads the task's keys (its own table, and fitness.* and protocol.* where they apply to
  // t.learner: TrainingLearner::scored_population, fitness_sharing) into `t`, whose
  // learner and its keys are already read.
  void (*read_config)(ConfigReader& c, TrainConfig& t) = nullptr;
  // Sarsa's task-specific keys, read with the other sarsa.* keys.
  void (*read_sarsa_config)(ConfigReader& c, SarsaSettings& s) = nullptr;
  std::unique_ptr<Arena> (*make_arena)(const TrainConfig& t, int threads) = nullptr;
  // nullptr: Sarsa does not train on the task.
  SarsaCoding (*sarsa_coding)(const TrainConfig& t, const SarsaSettings& s) = nullptr;
  // An experiment's tests.* overrides of the champion protocol, set into a run's config.
  void (*apply_tests)(Config& config, const ExperimentTests& tests,
                      const std::string& from) = nullptr;
  // The baselines an experiment's tests.baselines may name, which its runs' experiment
  // baselines play (keepaway's keepers); empty: none.
  std::span<const std::string_view> test_baselines = {};
  // `experiment --scale`: shrinks the protocol's generations and game counts by `scale`.
  void (*scale_protocol)(Config& config, const TrainConfig& t, double scale,
                         const std::string& why) = nullptr;
};

// Every task training knows: the list's, in its order (the first is train.task's
// default), then any a task added while the program started (Registry::add).
Registry<TrainingTask>& training_registry();
inline const std::vector<const TrainingTask*>& training_tasks() {
  return training_registry().all();
}
// Reads train.task (default: the first registered task) and returns its task.
const TrainingTask& read_task(ConfigReader& c);

// kKeepawayTraining, ...: each task's registration, defined in its own file.
#define TESTBED_DECLARE_TRAINING(name, Name, id) extern const TrainingTask k##Name##Training;
TESTBED_TASKS(TESTBED_DECLARE_TRAINING)
#undef TESTBED_DECLARE_TRAINING

}  // namespace testbed::run
