// testbed keepaway eval: play N keepaway episodes with a baseline policy and report.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/task_options.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/baseline_policies.hpp"
#include "evolve/evaluate.hpp"
#include "evolve/rollout.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::cli {

namespace {

using namespace testbed::keepaway;

struct Summary {
  std::size_t episodes = 0;
  double mean = 0, sd = 0, se = 0, out = 0, taken = 0, limit = 0, sim_s = 0;
};

Summary summarise(const std::vector<Outcome>& outcomes) {
  Summary s;
  s.episodes = outcomes.size();
  for (const Outcome& o : outcomes) {
    s.sim_s += o.simulated_s;
    s.out += o.end_cause == "out";
    s.taken += o.end_cause == "taken";
    s.limit += o.end_cause == "limit";
  }
  const double n = static_cast<double>(s.episodes);
  s.mean = s.sim_s / n;
  double ss = 0;
  for (const Outcome& o : outcomes) ss += (o.reward - s.mean) * (o.reward - s.mean);
  s.sd = s.episodes > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  s.se = s.sd / std::sqrt(n);
  s.out /= n;
  s.taken /= n;
  s.limit /= n;
  return s;
}

std::string describe(const Params& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%dv%d on %g x %g m, profile %s, %s", p.keepers, p.takers, p.length,
                p.width, std::string(profile_name(p.profile)).c_str(),
                p.noise.perception == Perception::noisy ? "noisy perception" : "full-state perception");
  std::string s = buf;
  if (p.noise.movement == 0 && p.noise.kick == 0 && p.noise.turn == 0) s += ", no actuator noise";
  return s;
}

int eval(std::span<const std::string> args) {
  ArgParser parser("testbed keepaway eval",
                   "Plays keepaway episodes with a baseline keeper policy and reports the mean\n"
                   "episode duration (simulated seconds) with its standard error. Episode i uses\n"
                   "the random stream (seed, i), so results do not depend on --threads.");
  TaskOptions task;
  std::string policy_name = "hand-coded";
  parser.option("--policy", "random|always-hold|hand-coded", "keeper policy (default hand-coded)",
                [&](const std::string& v) { policy_name = v; });
  long episodes = 500;
  parser.option("--episodes", "N", "episodes to play (default 500)",
                [&](const std::string& v) { episodes = parse_integer("--episodes", v, 1, 100000000); });
  task.alias(parser, "--field", {"keepaway.length", "keepaway.width"}, "M", "square region side, 5 to 100 m (default 20)");
  task.alias(parser, "--keepers", {"keepaway.keepers"}, "K", "keepers, 2 to 11 (default 3)");
  task.alias(parser, "--takers", {"keepaway.takers"}, "T", "takers, 1 to 11 (default 2)");
  task.alias(parser, "--profile", {"keepaway.profile"}, "v19|classic", "server profile (default v19)");
  task.alias(parser, "--noise", {"keepaway.noise"}, "on|off", "all noise sources (default on)");
  std::uint64_t seed = 1;
  parser.option("--seed", "S", "run seed (default 1)", [&](const std::string& v) { seed = parse_seed("--seed", v); });
  int threads = 1;
  parser.option("--threads", "N", "worker threads (default 1)",
                [&](const std::string& v) { threads = static_cast<int>(parse_integer("--threads", v, 1, 256)); });
  std::string episodes_out, record;
  parser.option("--episodes-out", "FILE", "write one JSON line per episode (index, duration, end cause, end state)",
                [&](const std::string& v) { episodes_out = v; });
  parser.option("--record", "FILE", "write the first episode's trajectory (JSON, versioned)",
                [&](const std::string& v) { record = v; });
  bool json = false;
  parser.flag("--json", "print one JSON object instead of text", &json);
  task.add_to(parser);
  if (!parser.parse(args)) return 0;

  const Baseline baseline = parse_baseline(policy_name, "--policy");
  const Config config = task.build();
  ConfigReader reader(config);
  const Params params = read_params(reader);
  reader.finish();
  const KeepawayTask keepaway(params);
  auto make_policy = [&](std::size_t i) -> std::unique_ptr<Policy> {
    return std::make_unique<KeepawayBaselinePolicy>(baseline, params, Rng::stream(seed, {i, 1}));
  };

  if (!json) {
    std::printf("keepaway eval: %s, policy %s, %ld episodes, seed %llu, %d thread%s\n", describe(params).c_str(),
                policy_name.c_str(), episodes, static_cast<unsigned long long>(seed), threads, threads == 1 ? "" : "s");
    std::fflush(stdout);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Outcome> outcomes =
      evaluate_episodes(keepaway, make_policy, static_cast<std::size_t>(episodes), seed, threads);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Summary s = summarise(outcomes);

  if (!episodes_out.empty()) {
    std::string lines;
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      const Outcome& o = outcomes[i];
      lines += Json{{"episode", i}, {"duration_s", o.simulated_s}, {"end_cause", o.end_cause},
                    {"decisions", o.decisions}, {"end_state", o.terminal_state}}.dump() + "\n";
    }
    write_file_atomic(episodes_out, lines);
  }
  if (!record.empty()) {
    // Episode 0 again, recorded: same stream, same policy stream, so the same episode.
    KeepawayEpisode episode(params);
    KeepawayTrajectory trajectory;
    episode.record_to(&trajectory);
    std::unique_ptr<Policy> policy = make_policy(0);
    rollout(episode, *policy, {}, Rng::stream(seed, {0}));
    trajectory.policy = policy_name;
    save_trajectory(record, trajectory);
  }
  const double hours = s.sim_s / 3600.0;
  if (json) {
    std::printf("%s\n", Json{{"episodes", s.episodes}, {"mean_s", s.mean}, {"stderr_s", s.se}, {"std_s", s.sd},
                             {"out_fraction", s.out}, {"taken_fraction", s.taken}, {"limit_fraction", s.limit},
                             {"sim_hours", hours}, {"wall_s", wall}, {"x_realtime", s.sim_s / wall},
                             {"policy", policy_name}, {"seed", seed}, {"keepers", params.keepers},
                             {"takers", params.takers}, {"length", params.length}, {"width", params.width},
                             {"profile", profile_name(params.profile)}, {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
    return 0;
  }
  std::printf("result: mean duration %.3f s +- %.3f s (standard error), sd %.3f s\n", s.mean, s.se, s.sd);
  std::printf("        out %.1f %%, taken %.1f %%", 100 * s.out, 100 * s.taken);
  if (s.limit > 0) std::printf(", cut at max_cycles %.1f %%", 100 * s.limit);
  std::printf("\n");
  std::printf("        %.3f simulated hours in %.2f s wall: %.0fx real time\n", hours, wall, s.sim_s / wall);
  if (!episodes_out.empty()) std::printf("episodes written to %s\n", episodes_out.c_str());
  if (!record.empty()) std::printf("trajectory of episode 0 written to %s\n", record.c_str());
  return 0;
}

}  // namespace

int keepaway_command(std::span<const std::string> args) {
  return run_subcommand("testbed keepaway", {{"eval", "play keepaway episodes with a baseline policy", eval}},
                        args);
}

}  // namespace testbed::cli
