#pragma once
// What the command line does with each task: `testbed eval`, its named flags, `render`
// (played episodes and saved trajectories), `crossval`, `bench`, its own subcommands
// (`testbed keepaway eval`) and `experiment`'s baselines (`report` has its own registry,
// app/report/report_task.hpp). Each task fills one
// TaskCommands in its own file (src/app/tasks/<task>.cpp) for its line in trajectory/task_list.hpp;
// the commands find it by name and compare no task names themselves.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/args.hpp"
#include "app/keepaway_eval.hpp"
#include "app/live_recording.hpp"
#include "app/task_options.hpp"
#include "core/config.hpp"
#include "core/json_file.hpp"
#include "core/registry.hpp"
#include "evolve/experiment/experiment.hpp"
#include "evolve/play/policy_file.hpp"
#include "render/render.hpp"
#include "render/scene.hpp"
#include "sims/check.hpp"
#include "sims/task.hpp"
#include "trajectory/task_list.hpp"

namespace testbed::cli {

struct EvalRequest {
  const PolicyFile& file;
  const std::string& path;
  ConfigReader& reader;                // the policy's training keys, then the command line
  const EvalOptions& options;  // --episodes, --seed, --threads, --json, ...
  bool trace = false;
};

using Scenes = std::vector<std::unique_ptr<render::Scene>>;

struct RenderRequest {
  const PolicyFile* file;     // nullptr: the baseline called `policy`
  const std::string& policy;  // the policy file's path or the baseline's name
  ConfigReader& reader;       // the policy's training keys, then the command line
  long episodes;              // --episodes
  std::uint64_t seed;         // --seed
  const render::RenderSettings& settings;
};

// An experiment's baselines (its spec's tests.baselines), set up as `run` trains.
struct BaselinesRequest {
  const std::filesystem::path& dir;  // the experiment directory: DIR/baselines.json
  const run::ExperimentSpec& spec;
  const run::PlannedRun& run;  // the experiment's first run of this task
  int threads;
  bool quiet;
};

struct TaskCommands {
  std::string_view name;  // as in sims/task_registry.cpp and the training registry
  // Sets the task up from the request's reader, checks that the policy fits it, then
  // traces one episode or evaluates and reports; returns the exit code.
  int (*eval)(const EvalRequest& request);
  // The flags of EvalOptions its eval honours (app/eval_options.hpp); eval refuses the
  // others.
  std::span<const std::string_view> eval_flags = {};
  // Named flags for the task's keys (--field, --engine, ...: shorthand for --set), which
  // eval, render and the task's own subcommand offer; nullptr: none.
  void (*add_flags)(ArgParser& parser, TaskOptions& task) = nullptr;
  // The request's episodes, played with recording, as scenes; nullptr: the task has no
  // scene (render refuses it).
  Scenes (*render)(const RenderRequest& request) = nullptr;
  // A trajectory file (`--record`) as one scene; nullptr when the task writes none.
  Scenes (*render_trajectory)(const Json& doc, const std::string& path,
                              const render::RenderSettings& settings) = nullptr;
  // A recording attached to `episode` (one of the task's, from its Task), which draws the
  // state it shows now: the Python environments' render_mode="rgb_array"; nullptr: none.
  std::unique_ptr<LiveRecording> (*record_live)(Episode& episode) = nullptr;
  // The names of the task's baseline policies (eval, render and experiments take them
  // for POLICY); empty when it has none.
  std::span<const std::string_view> baselines = {};
  // "key=value" that render sets before the command line does, and why; empty for none.
  std::string_view render_limit = {}, render_limit_why = {};
  // `testbed crossval NAME`: a suite that is a list of checks (check_suite; the command
  // takes --json only), or one with options of its own (crossval, given the arguments
  // after the name: keepaway's, against the rcssserver reference); nullptr both when the
  // task has none. The summary is its line in `testbed crossval --help`.
  std::vector<Check> (*check_suite)() = nullptr;
  int (*crossval)(std::span<const std::string> args) = nullptr;
  std::string_view crossval_summary = {};
  // `testbed bench NAME`: the task's benchmark, given the arguments after the name;
  // nullptr: none.
  int (*bench)(std::span<const std::string> args) = nullptr;
  std::string_view bench_summary = {};
  // `testbed NAME SUBCOMMAND ...`: the task's own commands (`keepaway eval`,
  // `acrobot run`); empty: none.
  std::span<const Subcommand> subcommands = {};
  // `testbed experiment`: writes the baselines' results; nullptr: the task has none.
  void (*experiment_baselines)(const BaselinesRequest& request) = nullptr;
};

// Every task the command line knows, in the order `testbed tasks` lists them: the list's,
// then any a task added while the program started (Registry::add).
Registry<TaskCommands>& task_commands_registry();
inline std::span<const TaskCommands* const> task_commands() {
  return task_commands_registry().all();
}
// The task called `name`, or nullptr.
inline const TaskCommands* find_task_commands(std::string_view name) {
  return task_commands_registry().find(name);
}
// Every task's named flags (TaskCommands::add_flags).
void add_task_flags(ArgParser& parser, TaskOptions& task);
// The first task (in task_commands() order) with a baseline called `policy`, or nullptr.
const TaskCommands* task_of_baseline(std::string_view policy);
// For usage texts: "keepaway|acrobot|doublepole", and every task's baselines likewise
// (each name once, in task order).
std::string task_choices();
std::string baseline_choices();

// kKeepawayCommands, ...: each task's entry, defined in src/app/tasks/<task>.cpp.
#define TESTBED_DECLARE_COMMANDS(name, Name, id) extern const TaskCommands k##Name##Commands;
TESTBED_TASKS(TESTBED_DECLARE_COMMANDS)
#undef TESTBED_DECLARE_COMMANDS

// Plays one episode from (start, rng), printing every decision: the state, then what the
// policy's learner says made it (StoredPolicy::make_traced_policy), then how it ended.
void print_trace(const PolicyFile& file, Episode& episode, std::span<const double> start, Rng rng);

}  // namespace testbed::cli
