#pragma once
// The statistics the seeds compare runs with: the Wilcoxon rank-sum (Mann-Whitney U)
// test of two independent samples with the Hodges-Lehmann estimate of their shift and its
// distribution-free confidence interval, the sign test of one sample or of pairs, and
// Holm's step-down correction of a family of p-values. References: Hollander, Wolfe & Chicken,
// Nonparametric Statistical Methods (3rd ed.), section 4.1 (exact null distribution,
// normal approximation with the tie correction of the variance and a continuity correction
// of 1/2) and sections 4.2-4.3 (the shift's estimate and interval); Holm (1979),
// Scand. J. Statist. 6:65-70.
#include <optional>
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

// The alternative of a test of the shift of a over b: it differs from mu, lies above it,
// or below it.
enum class Tail { two_sided, greater, less };

// The rank-sum test of a - mu against b under the alternative `tail`: what R's
// wilcox.test(a, b, mu = mu, alternative = ..., exact = TRUE, correct = TRUE) computes
// (exact without ties in the shifted pooled sample, else the normal approximation with
// the tie correction and a continuity correction of 1/2 toward the mean).
RankSumResult wilcoxon_rank_sum(const std::vector<double>& a, const std::vector<double>& b,
                                double mu, Tail tail);

// P(Z > z) for a standard normal Z, and its inverse for 0 < tail < 1 (bisection).
double normal_upper_tail(double z);
double normal_upper_quantile(double tail);

// How far sample a lies above sample b: the median of the na * nb differences a_i - b_j
// (Hodges-Lehmann), and the interval [D(C), D(na nb + 1 - C)] between order statistics of
// those differences that covers the shift with at least `confidence` under the shift model.
// C is the largest count with P(U < C) <= (1 - confidence) / 2 under the exact null
// distribution when the test above would be exact, otherwise na nb / 2 - z sqrt(na nb
// (na + nb + 1) / 12) rounded to the nearest integer. Samples too small for any such
// interval leave `interval` empty. Both samples must be non-empty.
struct ShiftEstimate {
  struct Interval {
    double low = 0, high = 0;
  };
  double estimate = 0;
  std::optional<Interval> interval;
  bool exact = false;
};
ShiftEstimate hodges_lehmann_shift(const std::vector<double>& a, const std::vector<double>& b,
                                   double confidence = 0.95);

// The exact two-sided sign test (Hollander, Wolfe & Chicken, section 3.4): the chance
// under Binomial(above + below, 1/2) of a split at least as uneven as the one seen; 1 when
// both counts are 0. It tests a median against a value, or a paired difference against 0,
// and needs no symmetry, so it also serves 0/1 outcomes.
double sign_test_p(int above, int below);

// Holm-adjusted p-values, in the order given: compare each with the family-wise level.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace testbed
