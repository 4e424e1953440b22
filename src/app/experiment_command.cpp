// testbed experiment: every run of an experiment spec into one directory, resumable as a
// whole, then the keepaway baselines on each test field. Layout:
//   DIR/experiment.json   the spec's text, scale, runs per configuration, the run list
//   DIR/runs/<config>-runNN/   one `testbed train` run directory each
//   DIR/baselines.json    keepaway: each baseline on the trained field and the others
// Under MPI every rank walks the same run list; rank 0 decides what each run needs and
// the runs' games are spread over the ranks as in `testbed train`. With --cooperate
// several processes (a Slurm job array, or a loop of background jobs) share one
// directory: each claims the next run no other process holds (DIR/claims/<run>/lock,
// released by the kernel when its holder dies), and the one that finds every run finished
// writes the baselines.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/experiment_baselines.hpp"
#include "app/run_options.hpp"
#include "core/atomic_file.hpp"
#include "core/dir_lock.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/json_file.hpp"
#include "evolve/experiment/experiment.hpp"
#include "evolve/training/run_directory.hpp"
#include "evolve/training/trainer.hpp"

namespace testbed::cli {

namespace fs = std::filesystem;

namespace {

constexpr int kExperimentVersion = 1;

Json experiment_record(const run::ExperimentSpec& spec, const std::string& spec_text,
                       const fs::path& spec_file, const run::Scaling& scaling,
                       const std::vector<run::PlannedRun>& plan) {
  Json runs = Json::array();
  for (const run::PlannedRun& p : plan)
    runs.push_back(Json{{"name", p.name},
                        {"config", p.config},
                        {"index", p.index},
                        {"seed", p.seed},
                        {"task", p.task},
                        {"algorithm", p.algorithm}});
  Json configs = Json::array();
  for (const run::ExperimentConfig& c : spec.configs)
    configs.push_back(Json{{"name", c.name}, {"file", c.file.string()}, {"set", c.set}});
  return Json{{"format", "testbed-experiment"},
              {"version", kExperimentVersion},
              {"name", spec.name},
              {"description", spec.description},
              {"spec_file", spec_file.string()},
              {"spec_hash", content_hash(spec_text)},
              {"spec", spec_text},
              {"scale", scaling.scale},
              {"runs_per_config", plan.size() / spec.configs.size()},
              {"first_seed", spec.first_seed},
              {"configs", configs},
              {"runs", runs},
              {"provenance", provenance()}};
}

// A directory that holds this experiment already must hold it at the same scale, runs
// and spec; anything else would mix runs of two experiments.
void check_same_experiment(const fs::path& file, const Json& planned) {
  const Json old = read_json_file(file);
  const std::string src = file.string();
  check_format(old, "testbed-experiment", kExperimentVersion, src);
  for (const char* key : {"spec_hash", "scale", "runs_per_config", "first_seed"}) {
    if (json_field(old, key, src) != planned[key])
      throw UserError(src + ": this directory holds the experiment with " + key + " = " +
                      old[key].dump() + ", not " + planned[key].dump() +
                      "; continue it with the same spec, --scale and --runs, or choose another "
                      "--out");
  }
}

// What a directory holds while cooperating processes that started at the same moment set
// it up: runs/, claims/, the lock, experiment.json being written through its temporary
// file, and experiment.json itself (renamed into place between a look for it and this
// look at the rest), nothing else.
bool being_set_up(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name != "runs" && name != "claims" && name != "lock" && name != "experiment.json" &&
        !name.starts_with("experiment.json.tmp-"))
      return false;
  }
  return true;
}

// A cooperating process must be the batch's build: runs of two builds in one batch would
// be one batch in name only.
void check_same_build(const fs::path& file, const Json& planned) {
  const Json old = read_json_file(file);
  const auto commit = [](const Json& record) {
    return record.contains("provenance") ? record["provenance"].value("git_commit", "")
                                         : std::string();
  };
  if (commit(old) != commit(planned))
    throw UserError(file.string() + ": this batch is built by " + commit(old) +
                    "; this process is " + commit(planned) +
                    ": cooperating processes must run the batch's own build");
}

// How one pass over the plan ended: runs trained, and the unfinished runs other live
// processes hold (name and holder).
struct Pass {
  bool trained = false;
  std::vector<std::pair<std::string, std::string>> held;
};

enum class RunAction { done, resume, fresh };

// What run directory `dir` needs. A directory without a checkpoint never finished its
// first generation: it is started again.
RunAction inspect_run(const fs::path& dir, const std::string& planned_config) {
  if (!fs::exists(dir)) return RunAction::fresh;
  if (!fs::exists(dir / "checkpoint.json")) {
    fs::remove_all(dir);
    return RunAction::fresh;
  }
  if (read_file(dir / "config.toml") != planned_config)
    throw UserError((dir / "config.toml").string() +
                    " differs from the config the spec gives this run now; was the spec or a "
                    "config file edited? Restore it, or choose another --out");
  return run::RunDirectory::finished(dir) ? RunAction::done : RunAction::resume;
}

void print_plan(const run::ExperimentSpec& spec, const run::Scaling& scaling,
                const std::vector<run::PlannedRun>& plan, const fs::path& out, int threads,
                const run::Cluster* cluster) {
  std::printf("experiment %s: %zu configuration%s x %zu runs, scale %g -> %s (%d thread%s%s)\n",
              spec.name.c_str(), spec.configs.size(), spec.configs.size() == 1 ? "" : "s",
              plan.size() / spec.configs.size(), scaling.scale, out.string().c_str(), threads,
              threads == 1 ? "" : "s",
              cluster ? (", " + std::to_string(cluster->size()) + " MPI ranks").c_str() : "");
}

// What the command line asks for.
struct ExperimentArgs {
  std::string spec_file, out;
  run::Scaling scaling;
  int threads = 1;
  bool quiet = false, cooperate = false, wait = false, check = false;
};

// Parses the command line; nullopt when it asked for --help.
std::optional<ExperimentArgs> parse_experiment_args(std::span<const std::string> args,
                                                    run::Cluster* cluster) {
  ArgParser parser(
      "testbed experiment",
      "Runs every training run an experiment spec names (configurations x runs, each\n"
      "run its own `testbed train` directory under DIR/runs), then the keepaway\n"
      "baselines on every test field. Run it again to continue: finished runs are\n"
      "kept, an interrupted one resumes from its checkpoint. `testbed report DIR`\n"
      "then writes the report.\n\n"
      "  testbed experiment SPEC.toml --out DIR [--scale S] [--runs N] [--threads N]\n"
      "  mpirun -np R testbed experiment ...   (each generation's games over R ranks)\n"
      "  testbed experiment ... --cooperate    (several processes, one run each at a time)");
  ExperimentArgs a;
  parser.positional("SPEC", "experiment spec (e.g. assets/experiments/seed000-keepaway.toml)",
                    &a.spec_file, true);
  parser.option("--out", "DIR", "experiment directory (created, or continued)",
                [&](const std::string& v) { a.out = v; });
  parser.option("--scale", "S",
                "0 < S <= 1: multiply generations, reporting generations and test-game counts "
                "by S, rounding up (default 1)",
                [&](const std::string& v) {
                  a.scaling.scale = parse_finite("--scale", v);
                  if (!(a.scaling.scale > 0.0 && a.scaling.scale <= 1.0))
                    throw UsageError("--scale: '" + v + "' must be in (0, 1]");
                });
  parser.option("--runs", "N", "runs per configuration (default: the spec's)",
                [&](const std::string& v) {
                  a.scaling.runs = static_cast<int>(parse_integer("--runs", v, 1, 100000));
                });
  parser.option("--threads", "N", "worker threads per process (default 1)",
                [&](const std::string& v) {
                  a.threads = static_cast<int>(parse_integer("--threads", v, 1, 256));
                });
  parser.flag("--quiet", "no progress output", &a.quiet);
  parser.flag("--cooperate",
              "share DIR with other processes started with --cooperate (e.g. a Slurm job "
              "array): each trains the next run no other one holds; the last to finish writes "
              "the baselines",
              &a.cooperate);
  parser.flag("--wait",
              "with --cooperate: when the runs left are all held by other processes, wait for "
              "them (polling every 2 to 30 s) instead of leaving, and take over any whose "
              "process dies",
              &a.wait);
  parser.flag("--check",
              "read and check SPEC and every config it names, print the planned runs and exit; "
              "nothing is written",
              &a.check);
  add_rank_timeout_option(parser, cluster);
  if (!parser.parse(args)) return std::nullopt;
  if (!a.check && a.out.empty()) throw UsageError("testbed experiment: --out DIR is required");
  if (a.wait && !a.cooperate) throw UsageError("testbed experiment: --wait goes with --cooperate");
  return a;
}

// --check: the planned runs, nothing written.
void print_planned_runs(const ExperimentArgs& a) {
  const run::ExperimentSpec spec = run::parse_experiment_spec(read_file(a.spec_file), a.spec_file,
                                                              fs::path(a.spec_file).parent_path());
  for (const run::PlannedRun& p : run::plan_runs(spec, a.scaling))
    std::printf("%s: %s on %s, seed %llu\n", p.name.c_str(), p.algorithm.c_str(), p.task.c_str(),
                static_cast<unsigned long long>(p.seed));
}

// Creates `dir` (or checks that it holds this experiment) and locks it: one experiment
// process per directory, or any number of cooperating ones (their runs lock their own
// directories either way).
std::unique_ptr<DirLock> open_experiment_dir(const fs::path& dir, const Json& record,
                                             bool cooperate) {
  std::error_code looked;
  const bool dir_exists = fs::exists(dir, looked);
  if (looked)
    throw UserError("--out " + dir.string() + ": not a usable experiment directory (" +
                    looked.message() + "); choose another --out");
  if (dir_exists && !fs::exists(dir / "experiment.json") && !fs::is_empty(dir) &&
      !(cooperate && being_set_up(dir)))
    throw UserError(dir.string() +
                    " exists and is not an experiment directory; choose another --out");
  std::error_code made;
  fs::create_directories(dir / "runs", made);
  if (made)
    throw UserError("--out " + dir.string() + ": cannot create the experiment directory (" +
                    made.message() + "); choose another --out");
  auto lock =
      std::make_unique<DirLock>(dir, cooperate ? DirLock::Mode::shared : DirLock::Mode::exclusive);
  if (fs::exists(dir / "experiment.json")) {
    check_same_experiment(dir / "experiment.json", record);
    if (cooperate) check_same_build(dir / "experiment.json", record);
  } else
    write_json_file(dir / "experiment.json", record);
  return lock;
}

// The root process's walk over the plan: train what it can claim, wait (--wait) for what
// others hold, and write the baselines once every run has finished.
class Batch {
 public:
  Batch(const ExperimentArgs& a, const run::ExperimentSpec& spec,
        const std::vector<run::PlannedRun>& plan, run::TrainOptions& options)
      : a_(a), spec_(spec), plan_(plan), options_(options), dir_(a.out) {}

  int run() {
    const std::optional<Pass> last = train_what_is_claimable();
    if (!last) return stopped();
    if (!last->held.empty()) {
      next(false);
      if (!a_.quiet) {
        std::printf("experiment %s: %zu runs still held by other live processes:",
                    spec_.name.c_str(), last->held.size());
        for (const auto& [name, holder] : last->held)
          std::printf(" %s (process %s)", name.c_str(), holder.c_str());
        std::printf("; the last of them to finish writes the baselines\n");
      }
      return 0;
    }
    return finish();
  }

  // Rank 0 says, before each run, whether another one follows.
  bool next(bool more) const {
    if (options_.cluster) return options_.cluster->broadcast(more ? "run" : "end") == "run";
    return more;
  }

 private:
  // One pass trains what it can claim; a cooperating process rescans the plan after each
  // run it trained, so a run released by a process that died is picked up, and leaves
  // only when every unfinished run is held by a live process (or, with --wait, when every
  // run has finished). nullopt: stopped by a signal.
  std::optional<Pass> train_what_is_claimable() {
    for (int idle_polls = 0;;) {
      std::optional<Pass> last = pass();
      if (!last || !a_.cooperate) return last;  // one process: its one pass trained every run
      if (last->trained) {
        idle_polls = 0;
        continue;
      }
      if (last->held.empty() || !a_.wait) return last;
      // --wait: the runs others hold, polled every 2 to 30 s (no busy loop), one line a poll.
      if (!a_.quiet) {
        std::printf("experiment %s: waiting for %zu run%s held by other processes (%s ...)\n",
                    spec_.name.c_str(), last->held.size(), last->held.size() == 1 ? "" : "s",
                    last->held.front().first.c_str());
        std::fflush(stdout);
      }
      if (interrupted_nap(std::min(30, 2 << std::min(idle_polls++, 4)))) return std::nullopt;
    }
  }

  std::optional<Pass> pass() {
    Pass result;
    std::size_t at = 0;
    for (const run::PlannedRun& p : plan_) {
      options_.dir = dir_ / "runs" / p.name;
      ++at;
      // A cooperating process looks at a run only once it holds the run's claim: another
      // one may be starting it this moment.
      std::unique_ptr<DirLock> claim;
      if (a_.cooperate) {
        // A finished run no longer changes: checked against the plan without its claim.
        if (run::RunDirectory::finished(options_.dir)) {
          inspect_run(options_.dir, p.config_toml);
          continue;
        }
        fs::create_directories(dir_ / "claims" / p.name);
        std::string holder;
        claim = DirLock::try_lock(dir_ / "claims" / p.name, &holder);
        if (!claim) {
          result.held.emplace_back(p.name, holder);
          continue;
        }
      }
      const RunAction action = inspect_run(options_.dir, p.config_toml);
      if (action == RunAction::done) {
        if (!a_.quiet && !a_.cooperate)
          std::printf("[%zu/%zu] %s: finished earlier\n", at, plan_.size(), p.name.c_str());
        continue;
      }
      if (!a_.quiet)
        std::printf("[%zu/%zu] %s: %s (%s %s, seed %llu)\n", at, plan_.size(), p.name.c_str(),
                    action == RunAction::resume ? "resuming" : "starting", p.algorithm.c_str(),
                    p.task.c_str(), static_cast<unsigned long long>(p.seed));
      std::fflush(stdout);
      if (options_.interrupt->load()) return std::nullopt;  // stopped between runs
      next(true);
      const run::TrainStatus status = action == RunAction::resume
                                          ? run::train_resume(options_)
                                          : run::train_new(p.config_toml, options_);
      if (status == run::TrainStatus::stopped) return std::nullopt;
      result.trained = true;
      if (a_.cooperate) return result;  // rescan from the start
    }
    return result;
  }

  // The baselines once: by the one process that finds every run finished and holds their
  // claim, unless they are written already. Before the other ranks are let go: they wait
  // for "end" napping, not spinning in MPI_Finalize as they would after it.
  // A process that finds the claim held while the file is missing leaves them to their
  // writer, naming it as it names the holders of runs (with --wait, it waits for them).
  int finish() {
    std::unique_ptr<DirLock> baselines_claim;
    if (a_.cooperate) {
      fs::create_directories(dir_ / "claims" / "baselines");
      std::string holder;
      while (!(baselines_claim = DirLock::try_lock(dir_ / "claims" / "baselines", &holder)) &&
             !fs::exists(dir_ / "baselines.json")) {
        if (!a_.wait) {
          next(false);
          if (!a_.quiet)
            std::printf(
                "experiment %s: all %zu runs finished; the baselines are being written "
                "by another live process: baselines (process %s)\n",
                spec_.name.c_str(), plan_.size(), holder.c_str());
          return 0;
        }
        if (interrupted_nap(2)) return stopped();
      }
    }
    if ((!a_.cooperate || baselines_claim) && !fs::exists(dir_ / "baselines.json"))
      write_experiment_baselines(dir_, spec_, plan_, a_.threads, a_.quiet);
    next(false);
    if (!a_.quiet)
      std::printf(
          "experiment %s: all %zu runs finished; write the report with: testbed report %s\n",
          spec_.name.c_str(), plan_.size(), dir_.string().c_str());
    return 0;
  }

  int stopped() const {
    next(false);
    std::printf("experiment stopped; continue with the same command\n");
    return kStoppedExit;
  }

  // Sleeps `seconds` in steps of 0.1 s; true when SIGINT/SIGTERM came meanwhile.
  bool interrupted_nap(int seconds) const {
    for (int i = 0; i < 10 * seconds && !options_.interrupt->load(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return options_.interrupt->load();
  }

  const ExperimentArgs& a_;
  const run::ExperimentSpec& spec_;
  const std::vector<run::PlannedRun>& plan_;
  run::TrainOptions& options_;
  const fs::path dir_;
};

}  // namespace

int experiment_command(std::span<const std::string> args, run::Cluster* cluster) {
  const std::optional<ExperimentArgs> a = parse_experiment_args(args, cluster);
  if (!a) return 0;
  if (a->check) {
    print_planned_runs(*a);
    return 0;
  }
  run::TrainOptions options;
  options.threads = a->threads;
  options.quiet = a->quiet;
  options.interrupt = install_stop_signals();
  options.cluster = cluster;
  if (cluster != nullptr && !cluster->root()) {
    // The other ranks play the games of whichever run rank 0 says comes next.
    while (cluster->broadcast("end") == "run")
      if (run::train_worker(options) == run::TrainStatus::stopped) return kStoppedExit;
    return 0;
  }
  const std::string spec_text = read_file(a->spec_file);
  const run::ExperimentSpec spec =
      run::parse_experiment_spec(spec_text, a->spec_file, fs::path(a->spec_file).parent_path());
  const std::vector<run::PlannedRun> plan = run::plan_runs(spec, a->scaling);
  const Json record = experiment_record(spec, spec_text, a->spec_file, a->scaling, plan);
  const std::unique_ptr<DirLock> lock = open_experiment_dir(a->out, record, a->cooperate);
  if (!a->quiet) print_plan(spec, a->scaling, plan, a->out, a->threads, cluster);
  return Batch(*a, spec, plan, options).run();
}

}  // namespace testbed::cli
