#pragma once
// What a learner brings to training, defined once per learner in its own folder
// (evolve/<name>/<name>_training.cpp) for its line in evolve/play/learner_list.hpp: its config
// section and its defaults, its factory (whose Learner::save and load are its checkpoint
// codec), the policy files it writes, and what of a task's keys apply to it. The trainer,
// the config reader, the experiment planner and the tasks reach a learner only through
// this, so none of them compares learner names. How to add a learner:
// docs/architecture.md.
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"
#include "evolve/play/learner_list.hpp"
#include "evolve/play/stored_policy.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/learner.hpp"
#include "sims/task.hpp"

namespace testbed::run {

struct TrainConfig;
struct TrainingTask;

struct TrainingLearner {
  std::string_view name;     // the value of train.algorithm, and the prefix of its own keys
  std::string_view id;       // the versioned id (learner_list.hpp), for `testbed learners`
  std::string_view summary;  // one line for `testbed learners`
  // The protocol's defaults: train.levels' default and the most it allows (SBB's second
  // level builds on the first's frozen library).
  int default_levels = 1;
  int max_levels = 1;
  // Whether the arena scores a population of contestants by the task's fitness keys
  // (keepaway's fitness.games and history, the acrobot's point population); an online
  // learner scores its own episodes.
  bool scored_population = true;
  // Whether keepaway's phenotypic fitness sharing (fitness.sharing ...) is its.
  bool fitness_sharing = false;
  // Whether it trains on `task` (nullptr: on every task).
  bool (*trains_on)(const TrainingTask& task) = nullptr;
  // Reads its own keys into t.learner_settings; t.task is set, the task's keys are read
  // after (ConfigError names the key and what is allowed).
  void (*read_config)(ConfigReader& c, TrainConfig& t) = nullptr;
  std::unique_ptr<Learner> (*make)(const TrainConfig& t, const Task& task) = nullptr;
  // What a generation evaluates, for train's first line ("80 hosts").
  std::string (*population)(const TrainConfig& t) = nullptr;
  // The policy files it writes (evolve/play/stored_policy.hpp).
  const StoredPolicyFormat* policy_format = nullptr;
};

// TrainingLearner::make for a learner constructed as L(settings, task, seed) from the
// settings S its read_config stored (SBB's, NEAT's, CMA-ES's).
template <class L, class S>
std::unique_ptr<Learner> construct(const TrainConfig& t, const Task& task) {
  return std::make_unique<L>(t.learner_params<S>(), task, t.seed);
}

// Every learner, in learner_list.hpp's order (the first is train.algorithm's default).
const std::vector<const TrainingLearner*>& training_learners();
// Reads train.algorithm (default: the first learner) and returns its learner.
const TrainingLearner& read_learner(ConfigReader& c);
// Whether `learner` trains on `task`.
bool trains_on(const TrainingLearner& learner, const TrainingTask& task);
// The keys `learner` reads on `task` (its own and the task's part of them, e.g. the acrobot's
// sarsa.converge_*), with their defaults, for `testbed learners`.
std::map<std::string, ConfigReader::Value> learner_defaults(const TrainingLearner& learner,
                                                            const TrainingTask& task);

// kSbbLearner, ...: each learner's registration, defined in its own folder.
#define TESTBED_DECLARE_LEARNER(name, Name, id) extern const TrainingLearner k##Name##Learner;
TESTBED_LEARNERS(TESTBED_DECLARE_LEARNER)
#undef TESTBED_DECLARE_LEARNER

}  // namespace testbed::run
