#include "evolve/training/train_config.hpp"

#include <limits>

#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::run {

namespace {

// Run directories written by older builds carry another learner's table: Sarsa's [sarsa]
// was read for every algorithm and ignored but by Sarsa. Accepted there when every value
// given is that learner's default, so those runs still resume; in a user's config it is an
// error (finish() names the key).
void accept_default_tables(ConfigReader& c, const TrainConfig& t) {
  const Config empty;
  for (const TrainingLearner* other : training_learners()) {
    if (other == t.learner) continue;
    ConfigReader given_reader(c.config()), default_reader(empty);
    TrainConfig scratch, defaults;
    scratch.task = defaults.task = t.task;
    other->read_config(given_reader, scratch);
    other->read_config(default_reader, defaults);
    for (const auto& [key, value] : given_reader.resolved()) {
      if (!c.given(key)) continue;
      if (value != default_reader.resolved().at(key))
        throw ConfigError(key + " is a key of train.algorithm = \"" + std::string(other->name) +
                          "\", but train.algorithm = \"" + std::string(t.learner->name) +
                          "\" (this run directory's [" + std::string(other->name) +
                          "] table is not that learner's defaults)");
    }
  }
}

std::string learners_training_on(const TrainingTask& task) {
  std::string names;
  for (const TrainingLearner* l : training_learners())
    if (trains_on(*l, task)) names += (names.empty() ? "\"" : ", \"") + std::string(l->name) + "\"";
  return names;
}

}  // namespace

TrainConfig read_train_config(ConfigReader& c, ConfigSource source) {
  TrainConfig t;
  t.task = &read_task(c);
  t.seed = static_cast<std::uint64_t>(
      c.integer("train.seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  t.learner = &read_learner(c);
  const TrainingLearner& learner = *t.learner;
  if (!trains_on(learner, *t.task))
    throw ConfigError("train.algorithm = \"" + std::string(learner.name) +
                      "\" does not train on train.task = \"" + std::string(t.task->name) +
                      "\" (allowed there: " + learners_training_on(*t.task) + ")");
  t.levels = static_cast<int>(
      c.integer("train.levels", learner.default_levels, 1, learner.max_levels));
  t.generations = static_cast<int>(c.integer("train.generations", t.generations, 1, 1000000));
  t.checkpoint_every =
      static_cast<int>(c.integer("train.checkpoint_every", t.checkpoint_every, 1, 1000000));
  t.decision_budget = c.integer("train.decision_budget", t.decision_budget, 1,
                                std::numeric_limits<std::int64_t>::max());
  t.game_budget =
      c.integer("train.game_budget", t.game_budget, 0, std::numeric_limits<std::int64_t>::max());
  // Added after run directories were written: their config text (and hash) stays as it was.
  c.omit_when_default("train.game_budget", std::int64_t{0});
  learner.read_config(c, t);
  if (source == ConfigSource::run_directory) accept_default_tables(c, t);
  t.task->read_config(c, t);
  return t;
}

}  // namespace testbed::run
