#pragma once
// A seed's claims tested on an experiment's runs (`testbed report DIR --claims FILE`), one
// table row per claim (claim_spec.hpp), each part tested as claim_tests.hpp says. Verdicts:
// - a difference: reproduced (significant in the claimed direction), reversed
//   (significant against it), or not reproduced (neither);
// - an equivalence: equivalent (inside the measure's margin, even when a two-sided test
//   also finds a difference, which the row then says), differs (a two-sided test is
//   significant), or not shown equivalent;
// - an estimate: the seed's figure inside or outside our interval; a description: none.
// Holm's correction runs over the rows with a test; estimates and descriptions stay out.
// A row whose measure still moved between the last two reporting points says so in a
// column, and its verdict stands. The same table is written as JSON for machines.
#include <string>
#include <vector>

#include "app/report/claim_spec.hpp"
#include "app/report/claim_tests.hpp"
#include "app/report/experiment_results.hpp"
#include "core/json_file.hpp"

namespace testbed::cli {

struct ClaimRow {
  const Claim* claim = nullptr;
  std::vector<PartResult> parts;
  bool tested = false;      // a difference or equivalence row with every part tested
  double p = 1, holm_p = 1;  // the row's test (intersection-union over its parts) and Holm's
  double p_differs = 1, holm_differs = 1;  // equivalence rows: the two-sided difference
  std::string lean;         // "+" every part's effect above, "-" every part's below, "mixed"
  std::string verdict;      // as the table shows it
  std::string outcome;      // reproduced, reversed, not reproduced, equivalent, differs,
                            // not shown equivalent, inside, outside, description, not tested
};

struct ClaimsTable {
  const ClaimSet* claims = nullptr;
  double scale = 1;
  std::size_t family = 0;  // rows in Holm's family
  std::vector<ClaimRow> rows;
};

// A claim naming a configuration, measure or baseline the experiment lacks is an error
// naming the claims file.
ClaimsTable test_claims(const ExperimentResults& e, const ClaimSet& claims);
std::string claims_markdown(const ClaimsTable& t);
Json claims_json(const ClaimsTable& t);

// The report's section: test_claims, then claims_markdown.
std::string claims_section(const ExperimentResults& e, const ClaimSet& claims);

}  // namespace testbed::cli
