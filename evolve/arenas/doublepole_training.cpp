// Double-pole balancing's registration for training: its keys and arena. No Sarsa coding
// (the benchmark is the neuroevolution one) and no champion-protocol keys.
#include "core/config.hpp"
#include "evolve/arenas/doublepole_arena.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_task.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed::run {

namespace {

void read_config(ConfigReader& c, TrainConfig& t) { t.task_settings = doublepole::read_params(c); }

std::unique_ptr<Arena> make_arena(const TrainConfig& t, int) {
  return std::make_unique<DoublePoleArena>(t.settings<doublepole::Params>());
}

}  // namespace

// No Sarsa coding (Sarsa does not train on it) and no protocol keys.
const TrainingTask kDoublePoleTraining{.name = "doublepole",
                                       .id = kDoublePoleTaskId,
                                       .read_config = read_config,
                                       .make_arena = make_arena};

}  // namespace testbed::run
