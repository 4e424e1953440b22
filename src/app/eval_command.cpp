// testbed eval POLICY.json: evaluate a saved policy on its task. Keepaway reports as
// `keepaway eval` does; the acrobot reports decisions from hanging and the share of the
// 100 generalisation starts solved within 20 s (seed 001). --trace prints every decision
// of one episode: the state, every bid and the winner at each level.
#include <cstdio>
#include <functional>
#include <string>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/keepaway_eval.hpp"
#include "app/task_options.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/acrobot_generalisation.hpp"
#include "evolve/doublepole_tests.hpp"
#include "evolve/evaluate.hpp"
#include "evolve/policy_file.hpp"
#include "evolve/rollout.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/start_states.hpp"
#include "sims/doublepole/episode.hpp"
#include "sims/keepaway/episode.hpp"
#include "sims/task_registry.hpp"

namespace testbed::cli {

namespace {

// Prints each decision's state, then lets the (traced) policy decide and print its part.
class Tracing final : public Policy {
 public:
  explicit Tracing(Policy& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  int act(std::span<const double> obs) override {
    std::printf("decision %ld: state", n_++);
    for (double x : obs) std::printf(" %.4f", x);
    std::printf("\n");
    return inner_.act(obs);
  }

 private:
  Policy& inner_;
  long n_ = 0;
};

void print_trace(const PolicyFile& file, Episode& episode, std::span<const double> start, Rng rng) {
  const std::unique_ptr<Policy> policy = file.policy->make_traced_policy();
  Tracing tracing(*policy);
  const Outcome o = rollout(episode, tracing, start, rng);
  std::printf("episode ended: %s after %lld decisions, reward %.3f\n", o.end_cause.c_str(),
              static_cast<long long>(o.decisions), o.reward);
}

int eval_acrobot(const PolicyFile& file, const acrobot::Params& params, bool json) {
  const GeneralisationResult g = acrobot_generalisation(params, [&] { return file.make_policy(); });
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
                             {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
    return 0;
  }
  std::printf("acrobot eval: engine %s, case %d\n",
              std::string(acrobot::engine_name(params.engine)).c_str(), params.case_id);
  std::printf("result: from hanging %s in %lld decisions (%.2f s)\n",
              h.success ? "goal reached" : "goal not reached", static_cast<long long>(h.decisions),
              h.simulated_s);
  std::printf(
      "        generalisation starts solved within %.0f s: %d of 100 (%d reached at all, mean time "
      "%.2f s)\n",
      acrobot::kGeneralisationLimitS, solved, reached, g.mean_time_s);
  return 0;
}

int eval_doublepole(const PolicyFile& file, const doublepole::Params& params, bool json) {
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

}  // namespace

int eval_command(std::span<const std::string> args) {
  ArgParser parser("testbed eval",
                   "Evaluates a saved policy (from testbed train) on its task.\n\n"
                   "  testbed eval POLICY.json [--task keepaway|acrobot|doublepole] [task flags] "
                   "[--episodes "
                   "N] [--json] [--trace]");
  TaskOptions task;
  std::string policy_path, task_name;
  parser.positional("POLICY", "policy file (JSON, format testbed-policy)", &policy_path, true);
  parser.option("--task", "keepaway|acrobot|doublepole",
                "task to evaluate on (default: the one the policy was trained for)",
                [&](const std::string& v) { task_name = v; });
  KeepawayEvalOptions keepaway_options;
  keepaway_options.add_to(parser, task);
  task.alias(parser, "--engine", {"acrobot.engine"}, "ode|rk4",
             "acrobot physics engine (default ode)");
  task.alias(parser, "--case", {"acrobot.case"}, "1|2", "acrobot update case (default 1)");
  bool trace = false;
  parser.flag("--trace", "print every decision of one episode: state, bids, winners", &trace);
  task.add_to(parser);
  if (!parser.parse(args)) return 0;

  const PolicyFile file = read_policy_file(policy_path);
  std::fputs(task_version_note(file, policy_path).c_str(), stderr);
  if (task_name.empty()) task_name = file.task;
  if (find_task(task_name) == nullptr)
    throw UsageError("--task: unknown task '" + task_name + "' (allowed: " + task_names() + ")");
  // By default the task is set up as in training (the policy file's task_config).
  const Config config = task.build(training_task_keys(file, policy_path, task_name));
  ConfigReader reader(config);
  if (task_name == "keepaway") {
    const keepaway::Params params = keepaway::read_params(reader);
    reader.finish();
    check_policy_fits(file, policy_path, "keepaway", params.num_state_vars(), params.keepers);
    if (trace) {
      keepaway::KeepawayEpisode episode(params);
      print_trace(file, episode, {}, Rng::stream(keepaway_options.seed, {0}));
      return 0;
    }
    return run_keepaway_eval(
        params, policy_path, [&](std::size_t) { return file.make_policy(); }, keepaway_options);
  }
  if (task_name == "doublepole") {
    const doublepole::Params params = doublepole::read_params(reader);
    reader.finish();
    check_policy_fits(file, policy_path, "doublepole", params.velocities ? 6 : 3,
                      params.force_levels);
    if (trace) {
      doublepole::DoublePoleEpisode episode(params);
      print_trace(file, episode, {}, Rng(0));
      return 0;
    }
    return eval_doublepole(file, params, keepaway_options.json);
  }
  const acrobot::Params params = acrobot::read_params(reader);
  reader.finish();
  check_policy_fits(file, policy_path, "acrobot", 4, acrobot::kNumActions);
  if (trace) {
    acrobot::AcrobotEpisode episode(params);
    print_trace(file, episode, acrobot::hanging().as_array(), Rng(0));
    return 0;
  }
  return eval_acrobot(file, params, keepaway_options.json);
}

}  // namespace testbed::cli
