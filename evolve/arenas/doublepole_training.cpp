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

const TrainingTask kDoublePoleTraining{.name = "doublepole",
                                       .id = kDoublePoleTaskId,
                                       .angle_inputs = false,
                                       .read_config = read_config,
                                       .read_sarsa_config = nullptr,
                                       .make_arena = make_arena,
                                       .sarsa_coding = nullptr,
                                       .apply_tests = nullptr,
                                       .scale_protocol = nullptr};

}  // namespace testbed::run
