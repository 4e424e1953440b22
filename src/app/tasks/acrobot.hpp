#pragma once
// The acrobot's command-line parts that have files of their own, for its TaskCommands
// entry (tasks/acrobot.cpp).
#include <span>
#include <string>

namespace testbed::cli {

// `testbed acrobot run ...`, given the arguments after "run" (tasks/acrobot_command.cpp).
int acrobot_run_command(std::span<const std::string> args);
// `testbed bench acrobot ...` (tasks/acrobot_bench.cpp).
int acrobot_bench(std::span<const std::string> args);

}  // namespace testbed::cli
