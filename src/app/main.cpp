// testbed: the one executable. Exit codes: 0 success, 1 a check or run failed,
// 2 bad input (usage, config, files), 3 internal error.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/task_commands.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "evolve/distribution/cluster.hpp"

namespace {

// The usage text: the general commands, then each task's own (from the task registry).
std::string usage() {
  std::string text =
      "usage: testbed <command> [arguments]\n\n"
      "commands:\n"
      "  tasks               list the tasks, their versioned ids and config keys (--json)\n"
      "  learners            list the learners, their versioned ids and config keys (--json)\n"
      "  train               train a learner (testbed learners) on a task (run directory)\n"
      "  experiment          run a batch of training runs from an experiment spec (resumable)\n"
      "  report              write report.md and plots of an experiment directory\n"
      "  eval                evaluate a saved policy file on its task\n"
      "  inspect             summarise a policy file, or draw it as a Graphviz graph (--dot)\n"
      "  render              draw episodes or a recorded trajectory to PNG frames and MP4\n"
      "  crossval SUITE      cross-validate a task's physics (SUITE:";
  std::string suites, benches;
  for (const testbed::cli::TaskCommands* t : testbed::cli::task_commands()) {
    if (t->crossval || t->check_suite) suites.append(" ").append(t->name);
    if (t->bench) benches.append(" ").append(t->name).append(",");
  }
  text += suites + ")\n  bench BENCHMARK     measure costs as ratios (BENCHMARK:" + benches +
          " train, render)\n";
  for (const testbed::cli::TaskCommands* t : testbed::cli::task_commands()) {
    for (const testbed::cli::Subcommand& sub : t->subcommands) {
      char line[256];
      std::snprintf(line, sizeof line, "  %-19s %s\n",
                    (std::string(t->name) + " " + std::string(sub.name)).c_str(),
                    std::string(sub.summary).c_str());
      text += line;
    }
  }
  return text +
         "\nEvery command takes --help. 'testbed --version' prints the version and git commit.\n";
}

// "train, experiment, ..., keepaway": every command, for the unknown-command message.
std::string command_names() {
  std::string names = "train, experiment, report, eval, inspect, render, tasks, learners, crossval, bench";
  for (const testbed::cli::TaskCommands* t : testbed::cli::task_commands())
    if (!t->subcommands.empty()) names += ", " + std::string(t->name);
  return names;
}

int dispatch(const std::vector<std::string>& args, testbed::run::Cluster* cluster) {
  if (args.empty()) {
    std::fputs(usage().c_str(), stderr);
    return 2;
  }
  const std::string& cmd = args[0];
  const std::span<const std::string> rest(args.data() + 1, args.size() - 1);
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::fputs(usage().c_str(), stdout);
    return 0;
  }
  if (cmd == "--version") {
    std::printf("testbed %s (commit %s, %s build)\n", std::string(testbed::version()).c_str(),
                std::string(testbed::git_commit()).c_str(),
                std::string(testbed::build_type()).c_str());
    return 0;
  }
  if (cmd == "train") return testbed::cli::train_command(rest, cluster);
  if (cmd == "experiment") return testbed::cli::experiment_command(rest, cluster);
  if (cluster != nullptr)
    throw testbed::UsageError("'" + cmd +
                              "' runs as one process; only train and experiment run under MPI "
                              "with more than one rank");
  if (cmd == "report") return testbed::cli::report_command(rest);
  if (cmd == "eval") return testbed::cli::eval_command(rest);
  if (cmd == "inspect") return testbed::cli::inspect_command(rest);
  if (cmd == "render") return testbed::cli::render_command(rest);
  if (cmd == "tasks") return testbed::cli::tasks_command(rest);
  if (cmd == "learners") return testbed::cli::learners_command(rest);
  if (cmd == "crossval") return testbed::cli::crossval_command(rest);
  if (cmd == "bench") return testbed::cli::bench_command(rest);
  if (const testbed::cli::TaskCommands* t = testbed::cli::find_task_commands(cmd);
      t != nullptr && !t->subcommands.empty())
    return testbed::cli::run_subcommand("testbed " + cmd, t->subcommands, rest);
  throw testbed::UsageError("unknown command '" + cmd + "' (allowed: " + command_names() +
                            "; see 'testbed --help')");
}

int run(const std::vector<std::string>& args, testbed::run::Cluster* cluster) {
  // In an MPI job every rank parses the same arguments; rank 0 reports the errors that
  // all ranks meet alike, and each rank its own internal ones.
  const bool speaks = cluster == nullptr || cluster->root();
  try {
    return dispatch(args, cluster);
  } catch (const testbed::UserError& e) {
    if (speaks) std::fprintf(stderr, "testbed: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "testbed: internal error%s: %s\n",
                 speaks ? "" : (" on MPI rank " + std::to_string(cluster->rank())).c_str(),
                 e.what());
    return 3;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then makes write() fail with EFBIG, which the writers
  // report naming the file, instead of SIGXFSZ killing the process without a word and
  // leaving a temporary file behind.
  std::signal(SIGXFSZ, SIG_IGN);
  std::unique_ptr<testbed::run::Cluster> cluster = testbed::run::join_cluster(&argc, &argv);
  const std::vector<std::string> args(argv + 1, argv + argc);
  const int code = run(args, cluster.get());
  // A rank that failed cannot leave the others waiting for it: the whole job stops. Bad
  // input fails every rank alike, and rank 0 reports it: the others give it time to print
  // and abort the job itself (well under a second, more on a loaded machine) before they would.
  if (cluster && code != 0 && code != testbed::cli::kStoppedExit) {
    if (!cluster->root() && code == 2) std::this_thread::sleep_for(std::chrono::seconds(10));
    cluster->abort(code);
  }
  return code;
}
