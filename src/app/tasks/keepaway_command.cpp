// testbed keepaway eval: play N keepaway episodes with a baseline or a saved policy.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "app/args.hpp"
#include "app/keepaway_eval.hpp"
#include "app/task_commands.hpp"
#include "app/task_options.hpp"
#include "app/tasks/keepaway.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/names.hpp"
#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/play/policy_file.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::cli {

using namespace testbed::keepaway;

int keepaway_eval_command(std::span<const std::string> args) {
  ArgParser parser("testbed keepaway eval",
                   "Plays keepaway episodes with a baseline keeper policy or a saved policy file\n"
                   "and reports the mean episode duration (simulated seconds) with its standard\n"
                   "error. Episode i uses the random stream (seed, i), so results do not depend\n"
                   "on --threads.");
  TaskOptions task;
  std::string policy_name = "hand-coded";
  parser.option(
      "--policy", joined(keepaway::kBaselines.names(), "|") + "|FILE.json",
      "keeper policy: a baseline, or a policy file from testbed train (default hand-coded)",
      [&](const std::string& v) { policy_name = v; });
  EvalOptions options;
  kKeepawayCommands.add_flags(parser, task);
  options.add_to(parser);
  task.add_to(parser);
  if (!parser.parse(args)) return 0;

  const std::optional<Baseline> baseline = kBaselines.find(policy_name);
  if (!baseline && (policy_name.ends_with(".json") || std::filesystem::exists(policy_name))) {
    // A saved policy: the task is set up as in its training unless flags say otherwise.
    const PolicyFile file = read_policy_file(policy_name);
    std::fputs(task_version_note(file, policy_name).c_str(), stderr);
    const Config config = task.build(training_task_keys(file, policy_name, "keepaway"));
    ConfigReader reader(config);
    const Params params = read_params(reader);
    reader.finish();
    check_policy_fits(file, policy_name, "keepaway", params.num_state_vars(), params.keepers);
    return run_keepaway_eval(
        params, policy_name, [&](std::size_t) { return file.make_policy(); }, options);
  }
  const Config config = task.build();
  ConfigReader reader(config);
  const Params params = read_params(reader);
  reader.finish();
  if (!baseline)
    throw UsageError("--policy: unknown policy '" + policy_name +
                     "' (allowed: random, always-hold, hand-coded, or a policy file FILE.json)");
  return run_keepaway_eval(params, policy_name,
                           keepaway_baseline_factory(*baseline, params, options.seed), options);
}

}  // namespace testbed::cli
