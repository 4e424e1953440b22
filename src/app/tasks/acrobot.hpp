#pragma once
// The acrobot's command-line parts that have files of their own, for its TaskCommands
// entry (tasks/acrobot.cpp).
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "evolve/play/policy.hpp"
#include "sims/acrobot/params.hpp"

namespace testbed::cli {

// Seed 001's test of a policy (one fresh policy per episode): from hanging and from the 100
// generalisation starts, printed as text or JSON. `testbed eval` and `acrobot eval`.
int acrobot_report(const std::function<std::unique_ptr<Policy>()>& make_policy,
                   const acrobot::Params& params, bool json);

// `testbed acrobot run ...`, given the arguments after "run" (tasks/acrobot_command.cpp).
int acrobot_run_command(std::span<const std::string> args);
// `testbed acrobot eval ...`: acrobot_report of a baseline (tasks/acrobot_command.cpp).
int acrobot_eval_command(std::span<const std::string> args);
// `testbed bench acrobot ...` (tasks/acrobot_bench.cpp).
int acrobot_bench(std::span<const std::string> args);

}  // namespace testbed::cli
