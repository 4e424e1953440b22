// testbed crossval SUITE: each task's cross-validation suite, from the task registry
// (TaskCommands::check_suite or ::crossval); the command itself knows no suite.
#include <cstdio>
#include <vector>

#include "app/args.hpp"
#include "app/check_report.hpp"
#include "app/commands.hpp"
#include "app/task_commands.hpp"

namespace testbed::cli {

namespace {

// `testbed crossval NAME [--json]` for a suite that is a list of checks.
int run_check_suite(const TaskCommands& t, std::span<const std::string> args) {
  const std::string name(t.name);
  ArgParser parser("testbed crossval " + name,
                   std::string(t.crossval_summary) +
                       ".\nPrints each statistic with its bound and the bound's source. Exit 1 if "
                       "any check fails, 2 on bad input.");
  bool json = false;
  parser.flag("--json", "print {\"checks\": [...], \"pass\": bool, ...} instead of a table", &json);
  if (!parser.parse(args)) return 0;
  return checks_suite(name, t.check_suite(), json);
}

}  // namespace

int crossval_command(std::span<const std::string> args) {
  std::vector<Subcommand> suites;
  for (const TaskCommands* t : task_commands()) {
    if (t->crossval)
      suites.push_back({t->name, t->crossval_summary, t->crossval});
    else if (t->check_suite)
      suites.push_back({t->name, t->crossval_summary, [t](std::span<const std::string> rest) {
                          return run_check_suite(*t, rest);
                        }});
  }
  return run_subcommand("testbed crossval", suites, args, "suite");
}

}  // namespace testbed::cli
