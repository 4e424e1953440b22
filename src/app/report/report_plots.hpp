#pragma once
// The report's plots: the data as TSV files in DIR/plots/, a gnuplot script
// (DIR/plots/report.gp, pngcairo terminal) and the PNGs it draws into DIR.
#include <string>
#include <vector>

#include "app/report/experiment_results.hpp"
#include "app/report/report_kit.hpp"

namespace testbed::cli {

// Writes the data and the script and runs gnuplot. Throws UserError naming the command
// when gnuplot is missing or fails (the data and script stay for a rerun by hand).
std::vector<Plot> write_plots(const ExperimentResults& e);

}  // namespace testbed::cli
