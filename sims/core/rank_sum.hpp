#pragma once
// The statistics the seeds compare runs with: the Wilcoxon rank-sum (Mann-Whitney U)
// test of two independent samples and Holm's step-down correction of a family of
// p-values. References: Hollander, Wolfe & Chicken, Nonparametric Statistical Methods
// (3rd ed.), section 4.1 (exact null distribution, normal approximation with the tie
// correction of the variance and a continuity correction of 1/2); Holm (1979),
// Scand. J. Statist. 6:65-70.
#include <vector>

namespace testbed {

struct RankSumResult {
  double w = 0;  // sum of the ranks of sample a (midranks for ties)
  double u = 0;  // Mann-Whitney U of a: w - na (na + 1) / 2
  double z = 0;  // standardised statistic (0 when the exact test was used)
  double p = 1;  // two-sided
  bool exact = false;
};

// Exact p when there are no ties and na * nb <= 2500; the normal approximation otherwise.
// Both samples must be non-empty.
RankSumResult wilcoxon_rank_sum(const std::vector<double>& a, const std::vector<double>& b);

// Holm-adjusted p-values, in the order given: compare each with the family-wise level.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace testbed
