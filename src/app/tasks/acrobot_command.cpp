// testbed acrobot run: one episode of the acrobot height task with a baseline policy;
// testbed acrobot eval: seed 001's test of a baseline policy (hanging and 100 starts).
#include <cstdio>
#include <optional>

#include "app/args.hpp"
#include "app/task_commands.hpp"
#include "app/task_options.hpp"
#include "app/tasks/acrobot.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "core/names.hpp"
#include "evolve/arenas/acrobot_baseline_policy.hpp"
#include "evolve/play/rollout.hpp"
#include "sims/acrobot/baselines.hpp"
#include "sims/acrobot/dynamics.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/start_states.hpp"
#include "trajectory/file.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed::cli {

using namespace testbed::acrobot;

namespace {

Json state_json(const State& s) {
  return Json{
      {"theta1", s.theta1}, {"theta2", s.theta2}, {"dtheta1", s.dtheta1}, {"dtheta2", s.dtheta2}};
}

// What both subcommands take: the task's flags, a baseline and the seed of its streams.
struct BaselineFlags {
  TaskOptions task;
  std::string policy = "pump";
  std::uint64_t seed = 1;

  void add_to(ArgParser& parser, const char* seed_help) {
    kAcrobotCommands.add_flags(parser, task);
    parser.option("--policy", joined(acrobot::kBaselines.names(), "|"),
                  "policy (default pump: tau = -sign(dtheta1))",
                  [this](const std::string& v) { policy = v; });
    parser.option("--seed", "S", seed_help,
                  [this](const std::string& v) { seed = parse_seed("--seed", v); });
  }
  Baseline baseline() const { return kBaselines.parse(policy, "--policy", "policy"); }
  // The robot and timing the flags, --config and --set give (a coarse ODE step warns).
  Params params() const {
    const Config config = task.build();
    ConfigReader reader(config);
    const Params p = read_params(reader);
    reader.finish();
    if (auto warning = p.coarse_ode_warning()) std::fprintf(stderr, "%s\n", warning->c_str());
    return p;
  }
};

}  // namespace

int acrobot_run_command(std::span<const std::string> args) {
  ArgParser parser("testbed acrobot run",
                   "Runs one acrobot episode (height task) and prints its result. Angles are\n"
                   "Sutton & Barto radians: theta1 = 0 hanging, counter-clockwise positive.");
  BaselineFlags flags;
  flags.add_to(parser, "seed of the random policy's stream (default 1)");
  std::optional<double> theta1, theta1_seed;
  parser.option("--theta1", "X", "start angle of link 1 in radians (default 0, hanging)",
                [&](const std::string& v) { theta1 = parse_finite("--theta1", v); });
  parser.option("--theta1-seed", "X",
                "start angle in seed 001's convention (1.5 pi = hanging), converted",
                [&](const std::string& v) { theta1_seed = parse_finite("--theta1-seed", v); });
  std::string record;
  parser.option("--record", "FILE", "write the trajectory (JSON, versioned) to FILE",
                [&](const std::string& v) { record = v; });
  bool json = false;
  parser.flag("--json", "print one JSON object instead of text", &json);
  flags.task.add_to(parser);
  if (!parser.parse(args)) return 0;

  if (theta1 && theta1_seed)
    throw UsageError("testbed acrobot run: give --theta1 or --theta1-seed, not both");
  const Baseline baseline = flags.baseline();
  const Params params = flags.params();
  const std::uint64_t seed = flags.seed;

  State start = hanging();
  if (theta1) start.theta1 = wrap_angle(*theta1);
  if (theta1_seed) start.theta1 = theta1_from_seed(*theta1_seed);

  AcrobotEpisode episode(params);
  AcrobotTrajectory trajectory;
  if (!record.empty()) episode.record_to(&trajectory);
  AcrobotBaselinePolicy policy(baseline, Rng::stream(seed, {0}));

  if (!json) {
    std::printf("acrobot: engine %s, case %d (decision every %g s, %d x %g s steps",
                std::string(engine_name(params.engine)).c_str(), params.case_id,
                params.decision_interval_s, params.steps_per_decision, params.integration_step_s());
    if (params.engine == EngineKind::ode) std::printf(", ODE step %g s", params.ode_step_s());
    std::printf("), lc %g m, velocity limits %s, policy %s\n", params.model.lc1,
                params.model.velocity_limits ? "on" : "off", policy.name().c_str());
    std::printf("start: theta1 %.6f rad, theta2 %.6f rad, at rest\n", start.theta1, start.theta2);
  }
  // Progress every 5 s of simulated time.
  const int report_every = std::max(1, static_cast<int>(5.0 / params.decision_interval_s + 0.5));
  const auto start_array = start.as_array();
  const Outcome outcome =
      rollout(episode, policy, start_array, Rng::stream(seed, {1}), [&](const Episode&) {
        if (json || episode.done() || episode.decisions() % report_every != 0) return;
        std::printf("  t %6.1f s  decision %4d  tip height %+.3f m  (max %+.3f m)\n",
                    episode.time_s(), episode.decisions(),
                    tip_height(params.model, episode.state()), episode.max_tip_height());
        std::fflush(stdout);
      });

  if (!record.empty()) {
    trajectory.policy = policy.name();
    trajectory::save(record, trajectory);
  }
  if (json) {
    Json out{{"task_id", std::string(kAcrobotTaskId)},
             {"engine", engine_name(params.engine)},
             {"case", params.case_id},
             {"lc", params.model.lc1},
             {"velocity_limits", params.model.velocity_limits},
             {"ode_step_s", params.engine == EngineKind::ode ? Json(params.ode_step_s()) : Json()},
             {"policy", policy.name()},
             {"start", state_json(start)},
             {"reached", outcome.success},
             {"decisions", outcome.decisions},
             {"time_s", outcome.simulated_s},
             {"max_height", episode.max_tip_height()},
             {"final_state", state_json(episode.state())},
             {"provenance", provenance()}};
    std::printf("%s\n", out.dump(2).c_str());
  } else if (outcome.success) {
    std::printf(
        "result: goal reached after %lld decisions (%.2f s simulated), max tip height %.3f m\n",
        static_cast<long long>(outcome.decisions), outcome.simulated_s, episode.max_tip_height());
  } else {
    std::printf(
        "result: goal not reached in %lld decisions (%.2f s simulated), max tip height %.3f m\n",
        static_cast<long long>(outcome.decisions), outcome.simulated_s, episode.max_tip_height());
  }
  if (!json && !record.empty()) std::printf("trajectory written to %s\n", record.c_str());
  return 0;
}

int acrobot_eval_command(std::span<const std::string> args) {
  ArgParser parser(
      "testbed acrobot eval",
      "Tests a baseline policy as `testbed eval` tests a champion: one episode from\n"
      "hanging and one from each of seed 001's 100 generalisation starts (theta1\n"
      "within pi/2 of hanging, at rest), solved when the goal is reached within 20 s.");
  BaselineFlags flags;
  flags.add_to(parser, "seed of the random policy's streams, one per episode (default 1)");
  bool json = false;
  parser.flag("--json", "print one JSON object instead of text", &json);
  flags.task.add_to(parser);
  if (!parser.parse(args)) return 0;

  const Baseline baseline = flags.baseline();
  const Params params = flags.params();
  std::uint64_t episode = 0;
  return acrobot_report(
      [&] {
        return std::make_unique<AcrobotBaselinePolicy>(baseline,
                                                       Rng::stream(flags.seed, {2 * episode++}));
      },
      params, json);
}

}  // namespace testbed::cli
