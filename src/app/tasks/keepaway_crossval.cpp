// testbed crossval keepaway: our keepaway against rcssserver 19's logs, the transition
// replay of a noise-free and a noisy log and the baselines' episode statistics
// (sims/keepaway/crossval.hpp).
#include <cmath>
#include <cstdio>

#include "app/check_report.hpp"
#include "app/keepaway_eval.hpp"
#include "app/tasks/keepaway.hpp"
#include "core/json_file.hpp"
#include "evolve/recording.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/crossval.hpp"

namespace testbed::cli {

namespace {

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

int keepaway_crossval(const CrossvalRequest& r) {
  const Config config = r.task.build();
  ConfigReader reader(config);
  keepaway::CrossvalOptions options;
  options.params = keepaway::read_params(reader);
  reader.finish();
  options.reference = r.reference;
  options.max_transitions = r.transitions;
  options.our_episodes = r.episodes;
  options.statistics = r.statistics;
  const keepaway::Params params = options.params;
  const keepaway::OurEpisodes ours = [&](const std::string& policy, long n) {
    const keepaway::Baseline b = *keepaway::find_baseline(policy);
    const PolicyFactory factory = keepaway_baseline_factory(b, params, 1);
    std::vector<keepaway::EpisodeFrames> out;
    for (long i = 0; i < n; ++i)
      out.push_back(keepaway::episode_from_trajectory(
          record_keepaway_episode(params, factory, 1, static_cast<std::size_t>(i), policy)));
    return out;
  };
  const keepaway::CrossvalReport report = keepaway::run_keepaway_crossval(options, ours);
  const int failed = count_failed(report.checks);
  if (r.json) {
    Json j = keepaway::to_json(report);
    j["reference"] = r.reference;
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
