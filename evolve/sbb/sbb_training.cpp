// SBB's registration for training (evolve/training/training_learner.hpp): sbb.* keys, two
// levels, keepaway's fitness sharing.
#include "core/config.hpp"
#include "evolve/sbb/sbb_learner.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"

namespace testbed::run {

namespace {

void read_config(ConfigReader& c, TrainConfig& t) { t.learner_settings = sbb::read_params(c); }

std::string population(const TrainConfig& t) {
  return std::to_string(t.learner_params<sbb::Params>().hosts) + " hosts";
}

}  // namespace

const TrainingLearner kSbbLearner{
    .name = "sbb",
    .id = "sbb-v1",
    .summary = "symbiotic bid-based GP: teams of bidding programs, two levels (specs/sbb.md)",
    .default_levels = 2,
    .max_levels = 2,
    .fitness_sharing = true,
    .read_config = read_config,
    .make = construct<SbbLearner, sbb::Params>,
    .population = population,
    .policy_format = &kSbbPolicyFormat};

}  // namespace testbed::run
