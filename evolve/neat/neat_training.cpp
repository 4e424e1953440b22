// NEAT's registration for training (evolve/training/training_learner.hpp): neat.* keys, one
// level; it shares fitness within its species, not by keepaway's sharing keys.
#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/neat/neat_learner.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::run {

namespace {

void read_config(ConfigReader& c, TrainConfig& t) {
  const neat::Params p = neat::read_params(c);
  if (p.sincos_inputs && !t.task->angle_inputs) {
    std::string for_tasks;
    for (const TrainingTask* task : training_tasks())
      if (task->angle_inputs)
        for_tasks +=
            (for_tasks.empty() ? "train.task = \"" : " or \"") + std::string(task->name) + "\"";
    throw ConfigError("neat.inputs = \"sincos\" is for " + for_tasks +
                      " (it encodes the two joint angles)");
  }
  t.learner_settings = p;
}

std::string population(const TrainConfig& t) {
  return std::to_string(t.learner_params<neat::Params>().population) + " genomes";
}

}  // namespace

const TrainingLearner kNeatLearner{
    .name = "neat",
    .id = "neat-v1",
    .summary = "NeuroEvolution of Augmenting Topologies (Stanley & Miikkulainen 2002; specs/neat.md)",
    .read_config = read_config,
    .make = construct<NeatLearner, neat::Params>,
    .population = population,
    .policy_format = &kNeatPolicyFormat};

}  // namespace testbed::run
