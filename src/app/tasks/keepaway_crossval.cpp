// testbed crossval keepaway: our keepaway against rcssserver 19's logs, the transition
// replay of a noise-free and a noisy log and the baselines' episode statistics
// (sims/keepaway/crossval.hpp).
#include <cmath>
#include <cstdio>

#include "app/args.hpp"
#include "app/check_report.hpp"
#include "app/keepaway_eval.hpp"
#include "app/task_options.hpp"
#include "app/tasks/keepaway.hpp"
#include "core/config.hpp"
#include "core/json_file.hpp"
#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/arenas/keepaway_session.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/crossval.hpp"
#include "sims/keepaway/episode.hpp"

#ifndef TESTBED_DEFAULT_REFERENCE
#define TESTBED_DEFAULT_REFERENCE "../shared/reference/keepaway-rcss/data"
#endif
#ifndef TESTBED_DEFAULT_RESTRICTED_REFERENCE
#define TESTBED_DEFAULT_RESTRICTED_REFERENCE "results/rcss-restricted"
#endif
#ifndef TESTBED_DEFAULT_FULL_PRECISION
#define TESTBED_DEFAULT_FULL_PRECISION "results/rcss-full-precision"
#endif

namespace testbed::cli {

namespace {

void print_keepaway_details(const keepaway::CrossvalReport& r) {
  constexpr std::size_t kShown = 40;
  for (const keepaway::ReplayedLog& log : r.replays) {
    const keepaway::ReplayResult* rr = &log.result;
    if (log.full_precision && !rr->ambiguous_cycles.empty()) {
      std::printf(
          "\nreplay %s: ambiguous cycles (within the inputs' precision of a "
          "threshold):\n",
          log.name.c_str());
      for (const auto& [cycle, what] : rr->ambiguous_cycles)
        std::printf("  cycle %6ld  %s\n", cycle, what.c_str());
    }
    const std::size_t n = rr->violations.size();
    if (n == 0) continue;
    // The checks count objects (one a cycle, however many of its quantities are out);
    // this list has a row a quantity.
    long objects = 0;
    for (const auto& [name, category] : rr->categories) objects += category.violations;
    std::printf(
        "\n%s: %zu quantities out of bounds, of %ld objects (the first %zu shown, "
        "--json lists all):\n",
        ("replay " + log.name).c_str(), n, objects, std::min(n, kShown));
    for (std::size_t i = 0; i < std::min(n, kShown); ++i) {
      const keepaway::TransitionViolation& v = rr->violations[i];
      std::printf("  cycle %6ld  %-9s %-17s %-8s residual %.3g > bound %.3g\n", v.cycle,
                  v.object.c_str(), v.category.c_str(), v.quantity.c_str(), v.residual, v.bound);
    }
  }
  for (const keepaway::CheckedSees& c : r.sees) {
    if (c.result.examples.empty()) continue;
    std::printf("\nsees %s: %ld violations (the first %zu):\n", c.name.c_str(),
                c.result.violations(), c.result.examples.size());
    for (const std::string& e : c.result.examples) std::printf("  %s\n", e.c_str());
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

int keepaway_crossval(std::span<const std::string> args) {
  ArgParser parser("testbed crossval keepaway",
                   "Cross-validates keepaway against rcssserver 19's logs: the transition replay\n"
                   "of a noise-free and a noisy log, and the episode statistics of the three\n"
                   "baselines. With --vision restricted: every see message of runs with the\n"
                   "server's 90-degree view cone against our see model, and the baselines'\n"
                   "statistics under restricted vision. Prints each statistic with its bound and\n"
                   "the bound's source. Exit 1 if any check fails, 2 on bad input (a missing or\n"
                   "malformed reference file).");
  bool json = false;
  parser.flag("--json", "print {\"checks\": [...], \"pass\": bool, ...} instead of a table", &json);
  keepaway::CrossvalOptions options;
  bool reference_given = false;
  parser.option("--reference", "DIR",
                "the folder of rcssserver runs (default the shared reference, " +
                    std::string(TESTBED_DEFAULT_REFERENCE) + "; with --vision restricted " +
                    TESTBED_DEFAULT_RESTRICTED_REFERENCE + ")",
                [&](const std::string& v) {
                  options.reference = v;
                  reference_given = true;
                });
  std::string vision = "360";
  parser.option("--vision", "360|restricted",
                "which suite: 360 (default, the benchmark's vision) or restricted (the "
                "server's visible_angle 90, as the reference's VISION=restricted runs; sets "
                "keepaway.visible_angle=90)",
                [&](const std::string& v) {
                  if (v != "360" && v != "restricted")
                    throw UsageError("--vision: '" + v + "' is not one of 360, restricted");
                  vision = v;
                });
  options.full_precision = TESTBED_DEFAULT_FULL_PRECISION;
  parser.option("--full-precision", "DIR",
                "the folder of full-precision rcssserver runs (default " +
                    options.full_precision.string() + ")",
                [&](const std::string& v) { options.full_precision = v; });
  options.our_episodes = 1000;
  parser.option("--episodes", "N", "our episodes per baseline for the statistics (default 1000)",
                [&](const std::string& v) {
                  options.our_episodes = parse_integer("--episodes", v, 2, 10000000);
                });
  options.max_transitions = 0;
  parser.option("--transitions", "N", "replay at most N cycles of each log (default all)",
                [&](const std::string& v) {
                  options.max_transitions = parse_integer("--transitions", v, 1, 1000000000);
                });
  bool no_statistics = false;
  parser.flag("--no-statistics", "the transition replay only", &no_statistics);
  TaskOptions task;
  task.alias(parser, "--profile", {"keepaway.profile"}, "v19|v15|classic",
             "our server profile (default v19, the reference's)");
  task.add_to(parser);
  if (!parser.parse(args)) return 0;
  options.statistics = !no_statistics;
  options.restricted = vision == "restricted";
  if (!reference_given)
    options.reference =
        options.restricted ? TESTBED_DEFAULT_RESTRICTED_REFERENCE : TESTBED_DEFAULT_REFERENCE;

  // Restricted vision is the server's own visible_angle unless a flag sets another (which
  // the suite then refuses by name).
  const Config config = options.restricted
                            ? task.build({{"keepaway.visible_angle=90", "--vision restricted"}})
                            : task.build();
  ConfigReader reader(config);
  options.params = keepaway::read_params(reader);
  reader.finish();
  const keepaway::Params params = options.params;
  const keepaway::OurEpisodes ours = [&](const std::string& policy, long n) {
    const keepaway::Baseline b = *keepaway::kBaselines.find(policy);
    const PolicyFactory factory = keepaway_baseline_factory(b, params, 1);
    // One server run's episodes, as the reference's are (keepaway_session.hpp).
    std::vector<keepaway::KeepawayTrajectory> recorded(static_cast<std::size_t>(n));
    play_keepaway_session(
        params, factory, 1, static_cast<std::size_t>(n),
        [&](std::size_t i, keepaway::KeepawayEpisode& e) { e.record_to(&recorded[i]); });
    std::vector<keepaway::EpisodeFrames> out;
    out.reserve(recorded.size());
    for (const keepaway::KeepawayTrajectory& t : recorded)
      out.push_back(keepaway::episode_from_trajectory(t));
    return out;
  };
  const keepaway::CrossvalReport report = keepaway::run_keepaway_crossval(options, ours);
  const int failed = count_failed(report.checks);
  if (json) {
    Json j = keepaway::to_json(report);
    j["reference"] = options.reference.string();
    j["provenance"] = provenance();
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    print_checks(report.checks);
    print_keepaway_details(report);
    if (options.restricted) {
      long messages = 0;
      for (const keepaway::CheckedSees& c : report.sees) messages += c.result.messages;
      std::printf("\nkeepaway cross-validation, restricted vision: %zu checks, %d failed; %ld see "
                  "messages of %zu runs compared\n",
                  report.checks.size(), failed, messages, report.sees.size());
    } else {
      std::printf(
          "\nkeepaway cross-validation: %zu checks, %d failed; %ld cycles of %zu logs "
          "replayed\n",
          report.checks.size(), failed, report.transition_cycles(), report.replays.size());
    }
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace testbed::cli
