// testbed crossval acrobot | doublepole | keepaway: the ODE acrobot and double pole
// against their RK4 references (acrobot: spec section 8), keepaway against rcssserver
// 19's logs (sims/keepaway/crossval.hpp).
#include <cstdio>
#include <filesystem>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/keepaway_eval.hpp"
#include "app/task_options.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "sims/acrobot/crossval.hpp"
#include "sims/doublepole/crossval.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/crossval.hpp"

#ifndef TESTBED_DEFAULT_REFERENCE
#define TESTBED_DEFAULT_REFERENCE "../shared/reference/keepaway-rcss/data"
#endif

namespace testbed::cli {

namespace {

void print_checks(const std::vector<Check>& checks) {
  std::printf("%-64s %12s  %-10s %s\n", "check", "value", "bound", "result");
  for (const auto& c : checks) {
    std::printf("%-64s %12.6g  %-10s %s\n", c.name.c_str(), c.value, c.bound_text().c_str(),
                c.pass() ? "pass" : "FAIL");
    if (!c.detail.empty()) std::printf("    %s\n", c.detail.c_str());
  }
}

int count_failed(const std::vector<Check>& checks) {
  int failed = 0;
  for (const auto& c : checks) failed += c.pass() ? 0 : 1;
  return failed;
}

// A suite that is only its checks (acrobot, doublepole).
int checks_suite(const std::string& suite, const std::vector<Check>& checks, bool json) {
  const int failed = count_failed(checks);
  if (json) {
    Json list = Json::array();
    for (const auto& c : checks) list.push_back(to_json(c));
    std::printf(
        "%s\n",
        Json{
            {"suite", suite}, {"checks", list}, {"pass", failed == 0}, {"provenance", provenance()}}
            .dump(2)
            .c_str());
  } else {
    print_checks(checks);
    std::printf("%s cross-validation: %zu checks, %d failed\n", suite.c_str(), checks.size(),
                failed);
  }
  return failed == 0 ? 0 : 1;
}

void print_keepaway_details(const keepaway::CrossvalReport& r) {
  constexpr std::size_t kShown = 40;
  for (const keepaway::ReplayResult* rr : {&r.noise_free, &r.noisy}) {
    const std::size_t n = rr->violations.size();
    if (n == 0) continue;
    std::printf("\n%s violations (%zu; the first %zu shown, --json lists all):\n",
                rr == &r.noise_free ? "noise-free replay" : "noisy replay", n, std::min(n, kShown));
    for (std::size_t i = 0; i < std::min(n, kShown); ++i) {
      const keepaway::TransitionViolation& v = rr->violations[i];
      std::printf("  cycle %6ld  %-9s %-17s %-8s residual %.3g > bound %.3g\n", v.cycle,
                  v.object.c_str(), v.category.c_str(), v.quantity.c_str(), v.residual, v.bound);
    }
  }
  if (r.statistics.empty()) return;
  std::printf("\n%-12s %-42s %-8s %16s %16s %7s %8s\n", "policy", "statistic", "unit", "rcssserver",
              "ours", "z", "p (Holm)");
  for (const keepaway::StatisticRow& s : r.statistics) {
    std::printf("%-12s %-42s %-8s %9.4g ± %-5.2g %9.4g ± %-5.2g %+7.2f %8.2g%s\n", s.policy.c_str(),
                s.name.c_str(), s.unit.c_str(), s.ref, s.ref_se, s.ours, s.ours_se, s.z, s.p_holm,
                std::abs(s.z) > 3 ? "  |z| > 3" : "");
    if (!s.note.empty()) std::printf("%-12s   %s\n", "", s.note.c_str());
  }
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
  // The suites that are only their checks, one line per task; keepaway's reads the
  // rcssserver reference and has options of its own.
  static constexpr struct {
    std::string_view name;
    std::vector<Check> (*run)();
  } kCheckSuites[] = {{"acrobot", acrobot::run_crossval}, {"doublepole", doublepole::run_crossval}};
  for (const auto& s : kCheckSuites) {
    if (s.name != suite) continue;
    if (!task.empty())
      throw UsageError("testbed crossval " + suite + " takes no --set, --config or --profile");
    return checks_suite(suite, s.run(), json);
  }
  if (suite != "keepaway")
    throw UsageError("testbed crossval: unknown suite '" + suite +
                     "' (allowed: acrobot, doublepole, keepaway)");

  const Config config = task.build();
  ConfigReader reader(config);
  keepaway::CrossvalOptions options;
  options.params = keepaway::read_params(reader);
  reader.finish();
  options.reference = reference;
  options.max_transitions = transitions;
  options.our_episodes = episodes;
  options.statistics = !no_statistics;
  const keepaway::Params params = options.params;
  const keepaway::OurEpisodes ours = [&](const std::string& policy, long n) {
    const keepaway::Baseline b = *keepaway::find_baseline(policy);
    const EpisodePolicyFactory factory = keepaway_baseline_factory(b, params, 1);
    std::vector<keepaway::EpisodeFrames> out;
    for (long i = 0; i < n; ++i)
      out.push_back(keepaway::episode_from_trajectory(
          record_keepaway_episode(params, factory, 1, static_cast<std::size_t>(i), policy)));
    return out;
  };
  const keepaway::CrossvalReport report = keepaway::run_keepaway_crossval(options, ours);
  const int failed = count_failed(report.checks);
  if (json) {
    Json j = keepaway::to_json(report);
    j["reference"] = reference;
    j["provenance"] = provenance();
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    print_checks(report.checks);
    print_keepaway_details(report);
    std::printf("\nkeepaway cross-validation: %zu checks, %d failed; %ld + %ld cycles replayed\n",
                report.checks.size(), failed, report.noise_free.transitions,
                report.noisy.transitions);
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace testbed::cli
