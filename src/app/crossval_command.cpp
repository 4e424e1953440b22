// testbed crossval acrobot: the ODE engine against the RK4 reference (spec section 8).
#include <cstdio>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "sims/acrobot/crossval.hpp"

namespace testbed::cli {

int crossval_command(std::span<const std::string> args) {
  ArgParser parser("testbed crossval",
                   "Runs a physics cross-validation suite and prints each statistic with its\n"
                   "bound and the bound's source. Exit 1 if any check fails.\n"
                   "Suites: acrobot (ODE against the RK4 reference and analytic facts).");
  std::string suite;
  parser.positional("SUITE", "acrobot", &suite, true);
  bool json = false;
  parser.flag("--json", "print {\"checks\": [...], \"pass\": bool} instead of a table", &json);
  if (!parser.parse(args)) return 0;
  if (suite != "acrobot") {
    throw UsageError("testbed crossval: unknown suite '" + suite + "' (allowed: acrobot)");
  }

  const std::vector<acrobot::Check> checks = acrobot::run_crossval();
  int failed = 0;
  for (const auto& c : checks) failed += c.pass() ? 0 : 1;
  if (json) {
    Json list = Json::array();
    for (const auto& c : checks) list.push_back(acrobot::to_json(c));
    std::printf("%s\n", Json{{"suite", "acrobot"}, {"checks", list}, {"pass", failed == 0},
                             {"provenance", provenance()}}.dump(2).c_str());
  } else {
    std::printf("%-40s %14s  %-18s %s\n", "check", "value", "bound", "result");
    for (const auto& c : checks) {
      std::printf("%-40s %14.6g  %-18s %s\n", c.name.c_str(), c.value, c.bound_text().c_str(),
                  c.pass() ? "pass" : "FAIL");
      if (!c.detail.empty()) std::printf("    %s\n", c.detail.c_str());
    }
    std::printf("acrobot cross-validation: %zu checks, %d failed\n", checks.size(), failed);
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace testbed::cli
