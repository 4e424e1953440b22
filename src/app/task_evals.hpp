#pragma once
// How `testbed eval` plays a policy on each task: one function per task (its own file,
// eval_<task>.cpp), found by the task's name in task_evals.cpp. Each sets its task up from
// `reader` (the policy's training keys, then the command line), checks that the policy
// fits it, and then traces one episode or evaluates and reports.
#include <span>
#include <string>
#include <string_view>

#include "app/keepaway_eval.hpp"
#include "core/config.hpp"
#include "evolve/policy_file.hpp"
#include "sims/task.hpp"

namespace testbed::cli {

struct EvalRequest {
  const PolicyFile& file;
  const std::string& path;
  ConfigReader& reader;
  const KeepawayEvalOptions& options;  // --episodes, --seed, --threads, --json, ...
  bool trace = false;
};

using TaskEval = int (*)(const EvalRequest& request);

// The eval of the task called `name`, or nullptr when it has none.
TaskEval find_task_eval(std::string_view name);

int eval_keepaway(const EvalRequest& request);
int eval_acrobot(const EvalRequest& request);
int eval_doublepole(const EvalRequest& request);

// Plays one episode from (start, rng), printing every decision: the state, then what the
// policy's learner says made it (StoredPolicy::make_traced_policy), then how it ended.
void print_trace(const PolicyFile& file, Episode& episode, std::span<const double> start, Rng rng);

}  // namespace testbed::cli
