#pragma once
// The baselines of an experiment (its spec's tests.baselines): played by the first run's
// task that has them (TaskCommands::experiment_baselines; keepaway's: every test field,
// as many games as the champions' tests), the reference lines of the report's charts.
#include <filesystem>
#include <vector>

#include "evolve/experiment/experiment.hpp"

namespace testbed::cli {

// Writes DIR/baselines.json (nothing when the spec names no baseline or no run's task has
// baselines); kept when it already holds the same games and fields.
void write_experiment_baselines(const std::filesystem::path& dir, const run::ExperimentSpec& spec,
                                const std::vector<run::PlannedRun>& plan, int threads, bool quiet);

}  // namespace testbed::cli
