#pragma once
// Keepaway's command-line parts that have files of their own, for its TaskCommands entry
// (tasks/keepaway.cpp).
#include "app/task_commands.hpp"

namespace testbed::cli {

// `testbed crossval keepaway` (tasks/keepaway_crossval.cpp).
int keepaway_crossval(const CrossvalRequest& request);
// An experiment's keepaway baselines (tasks/keepaway_baselines.cpp).
void keepaway_experiment_baselines(const BaselinesRequest& request);

}  // namespace testbed::cli
