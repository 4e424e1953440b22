#pragma once
// Playing and reporting keepaway episodes with any policy: what `testbed keepaway eval`
// and `testbed eval --task keepaway` share (flags, output, episode log, --record, --rcg).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "app/args.hpp"
#include "app/eval_options.hpp"
#include "app/task_options.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/params.hpp"
#include "trajectory/keepaway.hpp"

namespace testbed::cli {

// Plays the episodes (episode i on stream (seed, i)) and prints the report; returns 0.
int run_keepaway_eval(const keepaway::Params& params, const std::string& policy_name,
                      const PolicyFactory& make_policy, const EvalOptions& options);

}  // namespace testbed::cli
