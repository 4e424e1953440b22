#pragma once
// One part of a claim tested on a batch's finished runs (claims.hpp combines the parts of a
// row, adjusts over the rows and gives the verdict):
// - two configurations: Wilcoxon rank-sum, two-sided, with the Hodges-Lehmann shift and its
//   distribution-free interval; equivalence by two one-sided rank-sum tests against the
//   measure's margin (claim_measures.hpp); yes/no measures by their counts of runs, with
//   Newcombe's interval for equivalence;
// - a configuration against numbers or baselines: the sign test against the hardest;
// - a configuration against its own other measure: the paired sign test (a spread: each
//   run's distance to its sample's median at the two measures);
// - an estimate: the seed's figure against the interval of our shift or median.
#include <optional>
#include <string>
#include <vector>

#include "app/report/claim_spec.hpp"
#include "app/report/experiment_results.hpp"
#include "core/json_file.hpp"

namespace testbed::cli {

struct PartResult {
  std::string compared;    // "sbb-case1 vs sarsa-case1", "sbb-diversity vs 15.40", ...
  std::string measure;     // the part's measure
  std::string ours;        // our figures, in words
  std::string test;        // the test and its counts ("" when none)
  double p = 1;            // the part's own test (equivalence: TOST or one-sided)
  double p_differs = 1;    // equivalence: the two-sided test of a difference
  int direction = 0;       // the observed effect: +1 a above (or narrower), -1 below
  std::optional<bool> inside;  // estimate: the seed's figure inside our interval
  std::string not_tested;  // why there is no test (too few runs, no baselines yet), or ""
  std::vector<std::string> still_changing;  // configurations whose measure still moved
  std::size_t runs_a = 0, runs_b = 0;
  Json json;  // the same figures for machines
};

PartResult test_part(const ExperimentResults& e, const ClaimPart& p, double alpha);

}  // namespace testbed::cli
