// The double pole on the command line: `testbed eval` runs the benchmark's long test from
// the standard start and its 625-start generalisation test (docs/doublepole.md), with
// --record the long test's trajectory; `render` draws episodes from those starts, and
// --record files; `crossval doublepole` is its ODE-against-RK4 suite.
#include "render/scenes/doublepole.hpp"

#include <cstdio>

#include "app/scene_glue.hpp"
#include "app/task_commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/arenas/doublepole_generalisation.hpp"
#include "evolve/play/recording.hpp"
#include "sims/doublepole/crossval.hpp"
#include "sims/doublepole/episode.hpp"
#include "trajectory/file.hpp"

namespace testbed::cli {

namespace {

int report(const PolicyFile& file, const doublepole::Params& params, bool json) {
  const int balanced = doublepole_long_test(params, *file.make_policy());
  const int general = doublepole_generalisation(params, [&] { return file.make_policy(); });
  if (json) {
    std::printf("%s\n", Json{{"balanced_decisions", balanced},
                             {"long_test_decisions", doublepole::kLongTest},
                             {"generalisation_solved", general},
                             {"generalisation_starts", 625},
                             {"velocities", params.velocities},
                             {"engine", doublepole::engine_name(params.engine)},
                             {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
    return 0;
  }
  std::printf("doublepole eval: %s velocities, engine %s\n", params.velocities ? "with" : "without",
              std::string(doublepole::engine_name(params.engine)).c_str());
  std::printf(
      "result: balances %d of %d decisions from the standard start; %d of 625 "
      "generalisation starts for %d decisions (%d pass the benchmark)\n",
      balanced, doublepole::kLongTest, general, doublepole::kGeneralisationSteps,
      doublepole::kGeneralisationNeeded);
  return 0;
}

// What its eval honours of EvalOptions: the long test's trajectory, the report's form.
constexpr std::string_view kEvalFlags[] = {"--record", "--json"};

int eval(const EvalRequest& r) {
  const doublepole::Params params = doublepole::read_params(r.reader);
  r.reader.finish();
  check_policy_fits(r.file, r.path, "doublepole", params.velocities ? 6 : 3, params.force_levels);
  if (r.trace) {
    doublepole::DoublePoleEpisode episode(params);
    print_trace(r.file, episode, {}, Rng(0));
    return 0;
  }
  if (!r.options.record.empty()) {
    // The long test's episode, from the standard start, as `render --trajectory` reads it.
    check_output_file(r.options.record, "--record");
    const std::unique_ptr<Policy> policy = r.file.make_policy();
    trajectory::save(r.options.record, record_episode<doublepole::DoublePoleEpisode>(
                                           params, *policy, {}, Rng(0), r.path));
  }
  return report(r.file, params, r.options.json);
}

// Episode 0 from the benchmark's start, episode i > 0 from the (i-1)-th generalisation
// start (as `testbed eval` tests them).
Scenes render(const RenderRequest& r) {
  const doublepole::Params params = doublepole::read_params(r.reader);
  r.reader.finish();
  if (!r.file)
    throw UsageError(
        "testbed render --task doublepole: POLICY must be a policy file (the double pole has "
        "no baseline policies)");
  check_policy_fits(*r.file, r.policy, "doublepole", params.velocities ? 6 : 3,
                    params.force_levels);
  const std::vector<std::vector<double>> starts = doublepole::generalisation_starts();
  if (r.episodes > static_cast<long>(starts.size()) + 1)
    throw UsageError("--episodes: the double pole has " + std::to_string(starts.size() + 1) +
                     " start states to render (the benchmark's, then the generalisation starts)");
  return played_scenes<render::DoublePoleScene>(r, [&](std::size_t i) {
    const std::unique_ptr<Policy> policy = r.file->make_policy();
    return record_episode<doublepole::DoublePoleEpisode>(
        params, *policy, i == 0 ? std::span<const double>{} : starts[i - 1], Rng(0), r.policy);
  });
}

// The live frame: the state now, with no force decided from it yet.
void append_now(const doublepole::DoublePoleEpisode& e, doublepole::DoublePoleTrajectory& t) {
  const doublepole::State& s = e.state();
  t.frames.push_back({e.outcome().simulated_s, s.x, s.theta1, s.theta2, 0.0});
}

}  // namespace

// A balancing double pole would record 100 000 decisions: render draws 30 s by default.
const TaskCommands kDoublePoleCommands{.name = "doublepole",
                                       .eval = eval,
                                       .eval_flags = kEvalFlags,
                                       .render = render,
                                       .render_trajectory = trajectory_scene<
                                           render::DoublePoleScene,
                                           doublepole::doublepole_trajectory_from_json>,
                                       .record_live = live_recording<
                                           doublepole::DoublePoleEpisode,
                                           doublepole::DoublePoleTrajectory,
                                           render::DoublePoleScene, append_now>,
                                       .render_limit = "doublepole.max_decisions=1500",
                                       .render_limit_why = "testbed render (30 s by default)",
                                       .check_suite = doublepole::run_crossval,
                                       .crossval_summary =
                                           "ODE against the RK4 reference of Wieland's equations, "
                                           "and both against conservation laws"};

}  // namespace testbed::cli
