// testbed train: an SBB training run into a run directory, or its continuation.
#include <cstdio>
#include <filesystem>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/run_options.hpp"
#include "app/task_options.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/trainer.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::cli {

namespace {

// The run's outcome in one line: the final champion's test figures.
void print_result(const std::filesystem::path& dir) {
  const Json summary = read_json_file(dir / "summary.json");
  const Json& c = summary["final_champion"];
  if (c.contains("test")) {
    const Json& t = c["test"];
    std::printf(
        "result: final champion (phase %d, generation %d) keeps the ball %.2f s +- %.2f s over %d "
        "test games "
        "(out %.0f %%, taken %.0f %%)\n",
        c["phase"].get<int>(), c["generation"].get<int>(), t["mean"].get<double>(),
        t["stderr"].get<double>(), t["episodes"].get<int>(), 100 * t["out_fraction"].get<double>(),
        100 * t["taken_fraction"].get<double>());
  } else if (c.contains("hanging_decisions")) {
    std::printf(
        "result: final champion (level %d) %s from hanging in %lld decisions; %.0f %% of the "
        "generalisation starts solved\n",
        c["phase"].get<int>() - 1,
        c["hanging_solved"].get<bool>() ? "reaches the goal" : "does not reach the goal",
        static_cast<long long>(c["hanging_decisions"].get<std::int64_t>()),
        100 * c["generalisation_solved"].get<double>());
  } else if (c.contains("balanced_decisions")) {
    const std::string solved =
        c.contains("evaluations_to_solve")
            ? "solved after " + std::to_string(c["evaluations_to_solve"].get<long>()) +
                  " evaluations"
            : "not solved in " + std::to_string(c["evaluations"].get<long>()) + " evaluations";
    std::printf(
        "result: final champion balances %d decisions of 100000 from the standard start and %d "
        "of %d generalisation starts; %s\n",
        c["balanced_decisions"].get<int>(), c["generalisation_solved"].get<int>(),
        c["generalisation_starts"].get<int>(), solved.c_str());
  }
  std::printf(
      "        %.1f simulated hours, %lld games in %.1f s wall; run directory %s (champion.json, "
      "summary.json)\n",
      summary["sim_hours"].get<double>(),
      static_cast<long long>(summary["games"].get<std::int64_t>()), summary["wall_s"].get<double>(),
      dir.string().c_str());
}

// runs/<config name>-seed<S>, or with -2, -3, ... when that exists already, so the same
// command can be run again; an explicit --out that exists is an error instead.
std::filesystem::path default_run_dir(const std::string& config_file, std::uint64_t seed) {
  const std::string base =
      "runs/" + std::filesystem::path(config_file).stem().string() + "-seed" + std::to_string(seed);
  std::filesystem::path dir = base;
  for (int n = 2; std::filesystem::exists(dir); ++n) dir = base + "-" + std::to_string(n);
  return dir;
}

}  // namespace

int train_command(std::span<const std::string> args, run::Cluster* cluster) {
  ArgParser parser(
      "testbed train",
      "Trains SBB or NEAT policies (specs/sbb.md, specs/neat.md) or a linear Sarsa\n"
      "value function on keepaway or the acrobot, as the config says, into a run\n"
      "directory (config, per-generation log, checkpoints, champion policies,\n"
      "summary). Same config and seed give the same results with any --threads.\n"
      "SIGINT/SIGTERM stop at the end of the generation with a\n"
      "checkpoint; --resume DIR continues exactly where it stopped.\n\n"
      "  testbed train CONFIG [--out DIR] [--seed S] [--threads N] [--set key=value ...]\n"
      "  testbed train --resume DIR [--threads N]\n"
      "  mpirun -np R testbed train ...   (the games of each generation spread over R ranks)");
  TaskOptions task;
  std::string config_file, out, resume;
  parser.positional("CONFIG", "TOML experiment config (e.g. assets/experiments/quick.toml)",
                    &config_file, false);
  parser.option("--out", "DIR",
                "run directory to create (default runs/<config name>-seed<S>, numbered if taken)",
                [&](const std::string& v) { out = v; });
  parser.option("--resume", "DIR", "continue the run in DIR from its checkpoint",
                [&](const std::string& v) { resume = v; });
  parser.option("--seed", "S", "run seed (same as --set train.seed=S; decimal, as every command)",
                [&](const std::string& v) {
                  task.assign("train.seed=" + std::to_string(parse_seed("--seed", v)),
                              "--seed " + v);
                });
  run::TrainOptions options;
  parser.option("--threads", "N", "worker threads (default 1)", [&](const std::string& v) {
    options.threads = static_cast<int>(parse_integer("--threads", v, 1, 256));
  });
  parser.option("--stop-after", "G",
                "stop after G generations of this invocation, as an interrupt would",
                [&](const std::string& v) {
                  options.stop_after = parse_integer("--stop-after", v, 1, 1000000000);
                });
  parser.flag("--quiet", "no progress output", &options.quiet);
  bool check = false;
  parser.flag("--check",
              "read and check CONFIG (every key, range and combination), print the config the "
              "run would use and exit; nothing is written",
              &check);
  add_rank_timeout_option(parser, cluster);
  task.add_to(parser);
  if (!parser.parse(args)) return 0;
  if (check) {
    if (config_file.empty() || !resume.empty())
      throw UsageError("testbed train --check: give the CONFIG to check (not --resume)");
    task.use_config_file(config_file);
    const Config config = task.build();
    ConfigReader reader(config);
    run::read_train_config(reader);
    reader.finish();
    std::printf("%s", reader.resolved_toml().c_str());
    return 0;
  }

  options.interrupt = install_stop_signals();
  options.cluster = cluster;
  if (cluster && !cluster->root()) {
    // Rank 0 checks the arguments, reads the files and sends this rank what it needs.
    return run::train_worker(options) == run::TrainStatus::stopped ? kStoppedExit : 0;
  }

  run::TrainStatus status;
  if (!resume.empty()) {
    if (!config_file.empty() || !out.empty() || !task.empty())
      throw UsageError(
          "testbed train --resume DIR takes no CONFIG, --out, --seed or --set: the run directory "
          "holds its config");
    options.dir = resume;
    status = run::train_resume(options);
  } else {
    if (config_file.empty())
      throw UsageError("testbed train: give a CONFIG file, or --resume DIR (see --help)");
    task.use_config_file(config_file);
    const Config config = task.build();
    ConfigReader reader(config);
    const run::TrainConfig train = run::read_train_config(reader);
    reader.finish();
    options.dir =
        out.empty() ? default_run_dir(config_file, train.seed) : std::filesystem::path(out);
    if (!options.quiet)
      std::printf(
          "train: %s on %s, %d level%s x %d generations of %s, seed %llu, %d thread%s%s -> %s\n",
          std::string(train.learner->name).c_str(),
          std::string(train.task->name).c_str(), train.levels, train.levels == 1 ? "" : "s",
          train.generations, train.learner->population(train).c_str(), static_cast<unsigned long long>(train.seed),
          options.threads, options.threads == 1 ? "" : "s",
          cluster ? (" on each of " + std::to_string(cluster->size()) + " MPI ranks").c_str() : "",
          options.dir.string().c_str());
    status = run::train_new(reader.resolved_toml(), options);
  }
  if (status == run::TrainStatus::stopped) return kStoppedExit;
  if (!options.quiet) print_result(options.dir);
  return 0;
}

}  // namespace testbed::cli
