// testbed eval POLICY.json: evaluate a saved policy on its task (task_commands.hpp: each
// task's report). --trace prints every decision of one episode: the state, and what the
// policy's learner says made it (bids and winners, output activations).
#include <cstdio>
#include <string>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/keepaway_eval.hpp"
#include "app/task_commands.hpp"
#include "app/task_options.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/names.hpp"
#include "evolve/play/policy_file.hpp"
#include "sims/task_registry.hpp"

namespace testbed::cli {

int eval_command(std::span<const std::string> args) {
  ArgParser parser("testbed eval",
                   "Evaluates a saved policy (from testbed train) on its task.\n\n"
                   "  testbed eval POLICY.json [--task " +
                       task_choices() + "] [task flags] [--episodes N] [--json] [--trace]");
  TaskOptions task;
  std::string policy_path, task_name;
  parser.positional("POLICY", "policy file (JSON, format testbed-policy)", &policy_path, true);
  parser.option("--task", task_choices(),
                "task to evaluate on (default: the one the policy was trained for)",
                [&](const std::string& v) { task_name = v; });
  EvalOptions options;
  options.add_to(parser);
  add_task_flags(parser, task);
  bool trace = false;
  parser.flag("--trace", "print every decision of one episode: state, bids, winners", &trace);
  task.add_to(parser);
  if (!parser.parse(args)) return 0;

  const PolicyFile file = read_policy_file(policy_path);
  std::fputs(task_version_note(file, policy_path).c_str(), stderr);
  if (task_name.empty()) task_name = file.task;
  const TaskCommands* t = find_task_commands(task_name);
  if (t == nullptr)
    throw UsageError("--task: unknown task '" + task_name + "' (allowed: " + task_names() + ")");
  if (const std::vector<std::string> ignored = options.ignored(t->eval_flags); !ignored.empty())
    std::fprintf(stderr,
                 "testbed eval: %s %s not apply to the %s task's eval (it takes %s); ignored\n",
                 joined(ignored, ", ").c_str(), ignored.size() == 1 ? "does" : "do",
                 std::string(t->name).c_str(),
                 t->eval_flags.empty() ? "none of them" : joined(t->eval_flags, ", ").c_str());
  // By default the task is set up as in training (the policy file's task_config).
  const Config config = task.build(training_task_keys(file, policy_path, task_name));
  ConfigReader reader(config);
  return t->eval(EvalRequest{file, policy_path, reader, options, trace});
}

}  // namespace testbed::cli
