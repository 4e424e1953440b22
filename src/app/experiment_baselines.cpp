#include "app/experiment_baselines.hpp"

#include "app/task_commands.hpp"

namespace testbed::cli {

void write_experiment_baselines(const std::filesystem::path& dir, const run::ExperimentSpec& spec,
                                const std::vector<run::PlannedRun>& plan, int threads, bool quiet) {
  if (spec.tests.baselines.empty()) return;
  for (const run::PlannedRun& p : plan) {
    const TaskCommands* t = find_task_commands(p.task);
    if (t && t->experiment_baselines) {
      t->experiment_baselines(BaselinesRequest{dir, spec, p, threads, quiet});
      return;
    }
  }
}

}  // namespace testbed::cli
