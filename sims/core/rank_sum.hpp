#pragma once
// The statistics the seeds compare runs with: the Wilcoxon rank-sum (Mann-Whitney U)
// test of two independent samples, the sign test of one sample or of pairs, and Holm's
// step-down correction of a family of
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

// The exact two-sided sign test (Hollander, Wolfe & Chicken, section 3.4): the chance
// under Binomial(above + below, 1/2) of a split at least as uneven as the one seen; 1 when
// both counts are 0. It tests a median against a value, or a paired difference against 0,
// and needs no symmetry, so it also serves 0/1 outcomes.
double sign_test_p(int above, int below);

// Holm-adjusted p-values, in the order given: compare each with the family-wise level.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace testbed
