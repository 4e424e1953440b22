// Sarsa's registration for training (evolve/training/training_learner.hpp): sarsa.* keys, one
// level, its own episodes scored (no fitness keys); it trains on the tasks that give it a
// tile coding (TrainingTask::sarsa_coding).
#include "core/config.hpp"
#include "evolve/sarsa/sarsa_learner.hpp"
#include "evolve/sarsa/sarsa_settings.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::run {

namespace {

void read_config(ConfigReader& c, TrainConfig& t) {
  SarsaSettings s;
  sarsa::Params& p = s.params;
  p.alpha = c.real("sarsa.alpha", p.alpha, 1e-9, 100.0);
  p.gamma = c.real("sarsa.gamma", p.gamma, 0.0, 1.0);
  p.lambda = c.real("sarsa.lambda", p.lambda, 0.0, 1.0);
  p.epsilon = c.real("sarsa.epsilon", p.epsilon, 0.0, 1.0);
  p.tilings = static_cast<int>(c.integer("sarsa.tilings", p.tilings, 1, 4096));
  p.memory_bits = static_cast<int>(c.integer("sarsa.memory_bits", p.memory_bits, 4, 26));
  p.shared = c.boolean("sarsa.shared", p.shared);
  s.episodes_per_generation = static_cast<int>(
      c.integer("sarsa.episodes_per_generation", s.episodes_per_generation, 1, 100000000));
  s.max_hours = c.real("sarsa.max_simulated_hours", s.max_hours, 0.0, 1e9);
  if (t.task->read_sarsa_config) t.task->read_sarsa_config(c, s);
  t.learner_settings = s;
}

bool trains_on(const TrainingTask& task) { return task.sarsa_coding != nullptr; }

std::unique_ptr<Learner> make(const TrainConfig& t, const Task& task) {
  const auto& s = t.learner_params<SarsaSettings>();
  SarsaCoding coding = t.task->sarsa_coding(t, s);
  return std::make_unique<SarsaLearner>(s.params, std::move(coding.coder), coding.agents,
                                        s.episodes_per_generation, coding.convergence,
                                        SarsaLearner::Limits{s.max_hours}, task, t.seed);
}

std::string population(const TrainConfig& t) {
  return std::to_string(t.learner_params<SarsaSettings>().episodes_per_generation) +
         " learning episodes";
}

}  // namespace

const TrainingLearner kSarsaLearner{
    .name = "sarsa",
    .id = "sarsa-v1",
    .summary = "linear Sarsa(lambda) over tile coding, the value-function baseline (specs/keepaway.md 7)",
    .scored_population = false,
    .trains_on = trains_on,
    .read_config = read_config,
    .make = make,
    .population = population,
    .policy_format = &kSarsaPolicyFormat};

}  // namespace testbed::run
