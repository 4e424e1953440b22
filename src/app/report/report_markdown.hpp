#pragma once
// report.md of an experiment: what was run (spec, scale, runs), the tables, the plots
// and the rank-sum comparisons, with the published figures beside ours.
#include <string>
#include <vector>

#include "app/report/experiment_results.hpp"
#include "app/report/report_plots.hpp"

namespace testbed::cli {

// `claims`: the section claims_section() wrote (app/report/claims.hpp), or empty.
std::string report_markdown(const ExperimentResults& e, const std::vector<Plot>& plots,
                            const std::string& claims = {});

}  // namespace testbed::cli
