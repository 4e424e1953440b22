#pragma once
// The keepaway baselines of an experiment (its spec's tests.baselines), each played on
// the field the runs train on and on every other test field, with as many games as the
// champions' tests: the reference lines of the report's field-size chart.
#include <filesystem>
#include <vector>

#include "evolve/run/experiment.hpp"

namespace testbed::cli {

// Writes DIR/baselines.json (nothing when the spec names no baseline or has no keepaway
// run); kept when it already holds the same games and fields.
void write_experiment_baselines(const std::filesystem::path& dir, const run::ExperimentSpec& spec,
                                const std::vector<run::PlannedRun>& plan, int threads, bool quiet);

}  // namespace testbed::cli
