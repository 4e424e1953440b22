// Keepaway on the command line: `testbed eval` gives the same report as `keepaway eval`;
// `render` draws episodes as `keepaway eval` plays them, and --record files; `crossval
// keepaway` is tasks/keepaway_crossval.cpp.
#include "render/scenes/keepaway.hpp"

#include "app/scene_glue.hpp"
#include "app/tasks/keepaway.hpp"
#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/play/recording.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::cli {

namespace {

void add_flags(ArgParser& parser, TaskOptions& task) {
  task.alias(parser, "--field", {"keepaway.length", "keepaway.width"}, "M",
             "keepaway: square region side, 5 to 100 m (default 20)");
  task.alias(parser, "--keepers", {"keepaway.keepers"}, "K",
             "keepaway: keepers, 2 to 11 (default 3)");
  task.alias(parser, "--takers", {"keepaway.takers"}, "T", "keepaway: takers, 1 to 11 (default 2)");
  task.alias(parser, "--profile", {"keepaway.profile"}, "v19|v15|classic",
             "keepaway: server profile (default v19)");
  task.alias(parser, "--noise", {"keepaway.noise"}, "on|off",
             "keepaway: all noise sources (default on)");
}

int eval(const EvalRequest& r) {
  const keepaway::Params params = keepaway::read_params(r.reader);
  r.reader.finish();
  check_policy_fits(r.file, r.path, "keepaway", params.num_state_vars(), params.keepers);
  if (r.trace) {
    keepaway::KeepawayEpisode episode(params);
    print_trace(r.file, episode, {}, Rng::stream(r.options.seed, {0}));
    return 0;
  }
  return run_keepaway_eval(
      params, r.path, [&](std::size_t) { return r.file.make_policy(); }, r.options);
}

// Episode i as `keepaway eval` plays it.
Scenes render(const RenderRequest& r) {
  const keepaway::Params params = keepaway::read_params(r.reader);
  r.reader.finish();
  PolicyFactory make;
  if (r.file) {
    check_policy_fits(*r.file, r.policy, "keepaway", params.num_state_vars(), params.keepers);
    make = [&](std::size_t) { return r.file->make_policy(); };
  } else {
    const keepaway::Baseline b =
        keepaway::kBaselines.parse(r.policy, "POLICY for --task keepaway", "policy");
    make = keepaway_baseline_factory(b, params, r.seed);
  }
  return played_scenes<render::KeepawayScene>(r, [&](std::size_t i) {
    return record_batch_episode<keepaway::KeepawayEpisode>(params, make, r.seed, i, r.policy);
  });
}

const Subcommand kSubcommands[] = {
    {"eval", "play keepaway episodes with a baseline or saved policy", keepaway_eval_command}};


}  // namespace

const TaskCommands kKeepawayCommands{.name = "keepaway",
                                     .eval = eval,
                                     .eval_flags = kAllEvalFlags,
                                     .add_flags = add_flags,
                                     .render = render,
                                     .render_trajectory = trajectory_scene<
                                         render::KeepawayScene,
                                         keepaway::keepaway_trajectory_from_json>,
                                     // Every cycle's frame is recorded as it is reached: the
                                     // latest is the state now.
                                     .record_live = live_recording<keepaway::KeepawayEpisode,
                                                                   keepaway::KeepawayTrajectory,
                                                                   render::KeepawayScene>,
                                     .baselines = keepaway::kBaselines.names(),
                                     .crossval = keepaway_crossval,
                                     .crossval_summary =
                                         "against rcssserver 19's logs: transition replay of a "
                                         "noise-free and a noisy log, and episode statistics of "
                                         "the three baselines (--vision restricted: every see "
                                         "message under the server's 90-degree cone)",
                                     .bench = keepaway_bench,
                                     .bench_summary =
                                         "simulated seconds per wall second per core, "
                                         "against raw Box2D stepping of the same bodies",
                                     .subcommands = kSubcommands,
                                     .experiment_baselines = keepaway_experiment_baselines};

}  // namespace testbed::cli
