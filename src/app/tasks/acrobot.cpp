// The acrobot on the command line: `testbed eval` (and `acrobot eval` for a baseline)
// reports the decisions from hanging and the share of the 100 generalisation starts solved
// within 20 s (seed 001); `render` draws episodes from those starts, and --record files;
// `crossval acrobot` is its ODE-against-RK4 suite.
#include "render/scenes/acrobot.hpp"

#include <cstdio>

#include "app/scene_glue.hpp"
#include "app/task_commands.hpp"
#include "app/tasks/acrobot.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/arenas/acrobot_baseline_policy.hpp"
#include "evolve/arenas/acrobot_generalisation.hpp"
#include "evolve/play/recording.hpp"
#include "sims/acrobot/baselines.hpp"
#include "sims/acrobot/crossval.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/start_states.hpp"

namespace testbed::cli {

int acrobot_report(const std::function<std::unique_ptr<Policy>()>& make_policy,
                   const acrobot::Params& params, bool json) {
  const GeneralisationResult g = acrobot_generalisation(params, make_policy);
  const int solved = g.solved, reached = g.reached;
  const Outcome& h = g.hanging;
  if (json) {
    std::printf("%s\n", Json{{"hanging_solved", h.success},
                             {"hanging_decisions", h.decisions},
                             {"hanging_time_s", h.simulated_s},
                             {"generalisation_solved", g.solved_share()},
                             {"generalisation_reached", reached / 100.0},
                             {"generalisation_mean_time_s", g.mean_time_s},
                             {"engine", acrobot::engine_name(params.engine)},
                             {"case", params.case_id},
                             {"lc", params.model.lc1},
                             {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
    return 0;
  }
  std::printf("acrobot eval: engine %s, case %d, lc %g m\n",
              std::string(acrobot::engine_name(params.engine)).c_str(), params.case_id,
              params.model.lc1);
  std::printf("result: from hanging %s in %lld decisions (%.2f s)\n",
              h.success ? "goal reached" : "goal not reached", static_cast<long long>(h.decisions),
              h.simulated_s);
  std::printf(
      "        generalisation starts solved within %.0f s: %d of 100 (%d reached at all, mean time "
      "%.2f s)\n",
      acrobot::kGeneralisationLimitS, solved, reached, g.mean_time_s);
  return 0;
}

namespace {

void add_flags(ArgParser& parser, TaskOptions& task) {
  task.alias(parser, "--engine", {"acrobot.engine"}, "ode|rk4",
             "acrobot: physics engine (default ode)");
  task.alias(parser, "--case", {"acrobot.case"}, "1|2",
             "acrobot: update case, 1 = 5 Hz / 0.05 s steps, 2 = 20 Hz / 0.005 s steps "
             "(default 1)");
}

// What its eval honours of EvalOptions: the report's form.
constexpr std::string_view kEvalFlags[] = {"--json"};

int eval(const EvalRequest& r) {
  const acrobot::Params params = acrobot::read_params(r.reader);
  r.reader.finish();
  check_policy_fits(r.file, r.path, "acrobot", 4, acrobot::kNumActions);
  if (r.trace) {
    acrobot::AcrobotEpisode episode(params);
    print_trace(r.file, episode, acrobot::hanging().as_array(), Rng(0));
    return 0;
  }
  return acrobot_report([&] { return r.file.make_policy(); }, params, r.options.json);
}

// Episode 0 starts hanging (policy stream (seed, 0), as `acrobot run`), episode i > 0 from
// the (i-1)-th generalisation start of seed 001, policy stream (seed, 2i).
Scenes render(const RenderRequest& r) {
  const acrobot::Params params = acrobot::read_params(r.reader);
  r.reader.finish();
  PolicyFactory make;
  if (r.file) {
    check_policy_fits(*r.file, r.policy, "acrobot", 4, acrobot::kNumActions);
    make = [&](std::size_t) { return r.file->make_policy(); };
  } else {
    const acrobot::Baseline b =
        acrobot::kBaselines.parse(r.policy, "POLICY for --task acrobot", "policy");
    make = [&, b](std::size_t i) -> std::unique_ptr<Policy> {
      return std::make_unique<AcrobotBaselinePolicy>(b, Rng::stream(r.seed, {2 * i}));
    };
  }
  const std::vector<acrobot::State> starts = acrobot::generalisation_starts();
  if (r.episodes > static_cast<long>(starts.size()) + 1) {
    throw UsageError("--episodes: the acrobot has " + std::to_string(starts.size() + 1) +
                     " start states to render (hanging, then the generalisation starts)");
  }
  return played_scenes<render::AcrobotScene>(r, [&](std::size_t i) {
    const acrobot::State start = i == 0 ? acrobot::hanging() : starts[i - 1];
    const std::unique_ptr<Policy> policy = make(i);
    return record_episode<acrobot::AcrobotEpisode>(params, *policy, start.as_array(),
                                                   Rng::stream(r.seed, {2 * i + 1}), r.policy);
  });
}

// The live frame: the state now, with no torque decided from it yet.
void append_now(const acrobot::AcrobotEpisode& e, acrobot::AcrobotTrajectory& t) {
  t.frames.push_back(acrobot::frame_of(e.time_s(), e.state(), 0.0));
}

}  // namespace

namespace {

const Subcommand kSubcommands[] = {
    {"run", "run one acrobot episode with a baseline policy", acrobot_run_command},
    {"eval", "seed 001's test (hanging and the 100 generalisation starts) of a baseline policy",
     acrobot_eval_command}};

}  // namespace

const TaskCommands kAcrobotCommands{
    .name = "acrobot",
    .eval = eval,
    .eval_flags = kEvalFlags,
    .add_flags = add_flags,
    .render = render,
    .render_trajectory =
        trajectory_scene<render::AcrobotScene, acrobot::acrobot_trajectory_from_json>,
    .record_live = live_recording<acrobot::AcrobotEpisode, acrobot::AcrobotTrajectory,
                                  render::AcrobotScene, append_now>,
    .baselines = acrobot::kBaselines.names(),
    .check_suite = acrobot::run_crossval,
    .crossval_summary = "ODE against the RK4 reference and analytic facts",
    .bench = acrobot_bench,
    .bench_summary =
        "ns per decision, rk4 and ode, both cases, "
        "against raw dWorldStep on the same model",
    .subcommands = kSubcommands};

}  // namespace testbed::cli
