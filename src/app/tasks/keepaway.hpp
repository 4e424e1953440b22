#pragma once
// Keepaway's command-line parts that have files of their own, for its TaskCommands entry
// (tasks/keepaway.cpp).
#include "app/task_commands.hpp"

namespace testbed::cli {

// `testbed crossval keepaway ...`, given the arguments after "keepaway"
// (tasks/keepaway_crossval.cpp).
int keepaway_crossval(std::span<const std::string> args);
// `testbed bench keepaway ...` (tasks/keepaway_bench.cpp).
int keepaway_bench(std::span<const std::string> args);
// `testbed keepaway eval ...` (tasks/keepaway_command.cpp).
int keepaway_eval_command(std::span<const std::string> args);
// An experiment's keepaway baselines (tasks/keepaway_baselines.cpp).
void keepaway_experiment_baselines(const BaselinesRequest& request);

}  // namespace testbed::cli
