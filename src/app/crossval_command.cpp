// testbed crossval acrobot | doublepole | keepaway: the ODE acrobot and double pole
// against their RK4 references (acrobot: spec section 8), keepaway against rcssserver
// 19's logs (sims/keepaway/crossval.hpp).
#include <cstdio>

#include "app/args.hpp"
#include "app/check_report.hpp"
#include "app/commands.hpp"
#include "app/task_commands.hpp"
#include "app/task_options.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"

#ifndef TESTBED_DEFAULT_REFERENCE
#define TESTBED_DEFAULT_REFERENCE "../shared/reference/keepaway-rcss/data"
#endif

namespace testbed::cli {

namespace {

// "acrobot, doublepole, keepaway": the tasks with a suite.
std::string suites() {
  std::string names;
  for (const TaskCommands* t : task_commands())
    if (t->crossval || t->check_suite) names += (names.empty() ? "" : ", ") + std::string(t->name);
  return names;
}

}  // namespace

int crossval_command(std::span<const std::string> args) {
  ArgParser parser("testbed crossval",
                   "Runs a physics cross-validation suite and prints each statistic with its\n"
                   "bound and the bound's source. Exit 1 if any check fails, 2 on bad input.\n"
                   "Suites: acrobot (ODE against the RK4 reference and analytic facts);\n"
                   "doublepole (ODE against the RK4 reference of Wieland's equations, and both\n"
                   "against conservation laws);\n"
                   "keepaway (against rcssserver 19's logs: transition replay of a noise-free and\n"
                   "a noisy log, and episode statistics of the three baselines).");
  std::string suite;
  parser.positional("SUITE", "acrobot|doublepole|keepaway", &suite, true);
  bool json = false;
  parser.flag("--json", "print {\"checks\": [...], \"pass\": bool, ...} instead of a table", &json);
  std::string reference = TESTBED_DEFAULT_REFERENCE;
  parser.option(
      "--reference", "DIR",
      "keepaway: the folder of rcssserver runs (default the shared reference, " + reference + ")",
      [&](const std::string& v) { reference = v; });
  long episodes = 1000, transitions = 0;
  parser.option(
      "--episodes", "N", "keepaway: our episodes per baseline for the statistics (default 1000)",
      [&](const std::string& v) { episodes = parse_integer("--episodes", v, 2, 10000000); });
  parser.option("--transitions", "N", "keepaway: replay at most N cycles of each log (default all)",
                [&](const std::string& v) {
                  transitions = parse_integer("--transitions", v, 1, 1000000000);
                });
  bool no_statistics = false;
  parser.flag("--no-statistics", "keepaway: the transition replay only", &no_statistics);
  TaskOptions task;
  task.alias(parser, "--profile", {"keepaway.profile"}, "v19|v15|classic",
             "keepaway: our server profile (default v19, the reference's)");
  task.add_to(parser);
  if (!parser.parse(args)) return 0;
  // A task's suite: its checks alone (check_suite), or one with options (crossval).
  const TaskCommands* t = find_task_commands(suite);
  if (t == nullptr || (!t->crossval && !t->check_suite))
    throw UsageError("testbed crossval: unknown suite '" + suite + "' (allowed: " + suites() + ")");

  CrossvalRequest request{suite, task, json, reference, episodes, transitions, !no_statistics};
  if (t->crossval) return t->crossval(request);
  if (!task.empty())
    throw UsageError("testbed crossval " + suite + " takes no --set, --config or --profile");
  return checks_suite(suite, t->check_suite(), json);
}

}  // namespace testbed::cli
