#include "app/keepaway_eval.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/arenas/keepaway_session.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "evolve/play/episode_stats.hpp"
#include "evolve/play/recording.hpp"
#include "evolve/play/rollout.hpp"
#include "sims/keepaway/episode.hpp"
#include "trajectory/file.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed::cli {

using namespace testbed::keepaway;

namespace {

std::string describe(const Params& p) {
  char buf[256];
  std::snprintf(
      buf, sizeof buf, "%dv%d on %g x %g m, profile %s (min dash power %g), %s", p.keepers,
      p.takers, p.length, p.width, std::string(profile_name(p.profile)).c_str(),
      p.server.min_dash_power,
      p.noise.perception == Perception::noisy ? "noisy perception" : "full-state perception");
  std::string s = buf;
  if (p.noise.movement == 0 && p.noise.kick == 0 && p.noise.turn == 0) s += ", no actuator noise";
  return s;
}

}  // namespace

namespace {

// The episodes played again (episode i on the stream (seed, i), as evaluated; with
// --session, the whole session again) with the server-log recorder on; episodes cut at
// keepaway.max_cycles are left out (the server has no such end). Returns how many were
// left out.
long write_server_logs(const Params& params, const PolicyFactory& make_policy,
                       const EvalOptions& o) {
  const auto n = static_cast<std::size_t>(o.episodes);
  std::vector<ServerEpisode> logs(n);
  std::vector<Outcome> outcomes;
  if (o.session) {
    outcomes = play_keepaway_session(params, make_policy, o.seed, n,
                                     [&](std::size_t i, KeepawayEpisode& e) {
                                       e.server_log_to(&logs[i]);
                                     });
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      KeepawayEpisode e(params);
      e.server_log_to(&logs[i]);
      const std::unique_ptr<Policy> policy = make_policy(i);
      outcomes.push_back(rollout(e, *policy, {}, Rng::stream(o.seed, {i})));
    }
  }
  std::vector<ServerEpisode> episodes;
  long cut = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (outcomes[i].end_cause == end_cause_name(EndCause::limit)) {
      ++cut;
      continue;
    }
    episodes.push_back(std::move(logs[i]));
  }
  write_rcssserver_logs(o.rcg, params, episodes);
  return cut;
}

// Episode `o.record_episode` recorded as it was evaluated (with --session, after the
// episodes before it in the session).
KeepawayTrajectory record_evaluated_episode(const Params& params, const PolicyFactory& make_policy,
                                            const EvalOptions& o, const std::string& label) {
  if (!o.session)
    return record_batch_episode<KeepawayEpisode>(params, make_policy, o.seed, o.record_episode,
                                                 label);
  KeepawayTrajectory t;
  play_keepaway_session(params, make_policy, o.seed, o.record_episode + 1,
                        [&](std::size_t i, KeepawayEpisode& e) {
                          e.record_to(i == o.record_episode ? &t : nullptr);
                        });
  t.policy = label;
  return t;
}

}  // namespace

int run_keepaway_eval(const Params& params, const std::string& policy_name,
                      const PolicyFactory& make_policy, const EvalOptions& o) {
  const KeepawayTask keepaway(params);
  if (o.session && o.threads > 1)
    throw UsageError("--session plays the episodes in order, one after another, on one thread; "
                     "drop --threads " + std::to_string(o.threads) + " or --session");
  // Every output checked before the episodes are played.
  if (!o.episodes_out.empty()) check_output_file(o.episodes_out, "--episodes-out");
  if (!o.record.empty()) check_output_file(o.record, "--record");
  if (!o.rcg.empty()) {
    std::error_code ec;
    if (std::filesystem::exists(o.rcg, ec) && !std::filesystem::is_directory(o.rcg, ec))
      throw FileError("--rcg " + o.rcg + ": exists and is not a folder");
  }
  if (!o.json) {
    std::printf("keepaway eval: %s, policy %s, %ld %s, seed %llu, %d thread%s\n",
                describe(params).c_str(), policy_name.c_str(), o.episodes,
                o.session ? "episodes back to back (one server session)" : "episodes",
                static_cast<unsigned long long>(o.seed), o.threads, o.threads == 1 ? "" : "s");
    std::fflush(stdout);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Outcome> outcomes =
      o.session ? play_keepaway_session(params, make_policy, o.seed,
                                        static_cast<std::size_t>(o.episodes))
                : evaluate_episodes(keepaway, make_policy, static_cast<std::size_t>(o.episodes),
                                    o.seed, o.threads);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const EpisodeStats s = summarise(outcomes);

  if (!o.episodes_out.empty()) {
    std::string lines;
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      const Outcome& e = outcomes[i];
      lines += Json{{"episode", i},
                    {"duration_s", e.simulated_s},
                    {"end_cause", e.end_cause},
                    {"decisions", e.decisions},
                    {"end_state", e.terminal_state}}
                   .dump() +
               "\n";
    }
    write_file_atomic(o.episodes_out, lines);
  }
  const long rcg_cut = o.rcg.empty() ? 0 : write_server_logs(params, make_policy, o);
  if (!o.record.empty()) {
    trajectory::save(o.record, record_evaluated_episode(params, make_policy, o, policy_name));
  }
  const double hours = s.simulated_s / 3600.0;
  if (o.json) {
    std::printf("%s\n", Json{{"task_id", std::string(kKeepawayTaskId)},
                             {"episodes", s.episodes},
                             {"mean_s", s.mean},
                             {"stderr_s", s.se},
                             {"std_s", s.sd},
                             {"out_fraction", s.out},
                             {"taken_fraction", s.taken},
                             {"limit_fraction", s.limit},
                             {"sim_hours", hours},
                             {"wall_s", wall},
                             {"x_realtime", s.simulated_s / wall},
                             {"policy", policy_name},
                             {"seed", o.seed},
                             {"session", o.session},
                             {"keepers", params.keepers},
                             {"takers", params.takers},
                             {"length", params.length},
                             {"width", params.width},
                             {"profile", profile_name(params.profile)},
                             {"min_dash_power", params.server.min_dash_power},
                             {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
    return 0;
  }
  std::printf("result: mean duration %.3f s +- %.3f s (standard error), sd %.3f s\n", s.mean, s.se,
              s.sd);
  std::printf("        out %.1f %%, taken %.1f %%", 100 * s.out, 100 * s.taken);
  if (s.limit > 0) std::printf(", cut at max_cycles %.1f %%", 100 * s.limit);
  std::printf("\n");
  std::printf("        %.3f simulated hours in %.2f s wall: %.0fx real time\n", hours, wall,
              s.simulated_s / wall);
  if (!o.episodes_out.empty()) std::printf("episodes written to %s\n", o.episodes_out.c_str());
  if (!o.record.empty())
    std::printf("trajectory of episode %zu written to %s\n", o.record_episode, o.record.c_str());
  if (!o.rcg.empty()) {
    std::printf("rcssserver logs written to %s/ka.rcg and %s/ka.kwy", o.rcg.c_str(), o.rcg.c_str());
    if (rcg_cut > 0) std::printf(" (%ld episodes cut at max_cycles left out)", rcg_cut);
    std::printf("\n");
  }
  return 0;
}

}  // namespace testbed::cli
