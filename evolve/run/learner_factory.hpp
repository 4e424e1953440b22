#pragma once
// The learner a config asks for.
#include <memory>

#include "evolve/run/learner.hpp"
#include "evolve/run/train_config.hpp"
#include "sims/task.hpp"

namespace testbed::run {

std::unique_ptr<Learner> make_learner(const TrainConfig& config, const Task& task);

}  // namespace testbed::run
