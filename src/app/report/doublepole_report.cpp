// testbed report on double-pole experiments: runs solved, evaluations to solve and
// generalisation starts, beside the NEAT paper's figures (the tables alone: no plots).
#include "app/report/report_task.hpp"

namespace testbed::cli {

namespace {

std::string doublepole_tables(const ExperimentResults& e, Measures& measures) {
  const Measure evaluations = [](const RunResult& r) { return r.evaluations_to_solve; };
  const Measure general = [](const RunResult& r) -> std::optional<double> {
    return r.generalisation_starts;
  };
  measures.push_back({"evaluations to solve", evaluations});
  measures.push_back({"generalisation starts balanced (of 625)", general});
  std::string s =
      "## Champions (docs/doublepole.md)\n\n"
      "Each cell: median [quartiles]; mean ± standard error over runs (evaluations: over the "
      "solved runs).\n\n" +
      champions_table(e, "solved", evaluations, measures);
  s += "\n### Published figures\n\n"
       "Stanley & Miikkulainen 2002 (Evolutionary Computation 10(2)), as recalled in issue 17 "
       "(not checked against the paper): NEAT solves double-pole balancing with velocities in "
       "3 600 evaluations on average, with no failures, and without velocities in 33 184, its "
       "champions balancing 286 of the 625 generalisation starts.\n\n";
  return s;
}

std::optional<double> evaluations_to_solve(const RunResult& r, const std::string&, int back) {
  return back > 0 ? std::nullopt : r.evaluations_to_solve;
}

// The claims' measures (claim_measures.hpp); no margin of equivalence is fixed for it.
constexpr MeasureInfo kMeasures[] = {
    {"evaluations-to-solve", MeasureArgument::none, "", 0, false, evaluations_to_solve},
};

}  // namespace

const ReportTask kDoublePoleReport{
    .name = "doublepole", .tables = doublepole_tables, .claim_measures = kMeasures};

}  // namespace testbed::cli
