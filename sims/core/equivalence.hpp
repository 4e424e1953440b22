#pragma once
// Equivalence and estimation beside the rank-sum test (rank_sum.hpp), for claims that two
// learners are "as good as" each other, or one "at least as" good: two one-sided tests
// (TOST; Schuirmann 1987, J. Pharmacokin. Biopharm. 15:657-680) against margins fixed
// before the data, on the Hodges-Lehmann shift for measured values and on the difference
// of two proportions for yes/no outcomes; and the distribution-free interval of a median.
// Each is checked against R (tests/data/stats/make_reference.R).
#include <optional>
#include <vector>

namespace testbed {

// The shift of a over b (a - b) under the rank-sum test's shift model. at_least: the
// one-sided p of H0 "shift <= -margin" (a is worse by the margin or more); at_most: of H0
// "shift >= +margin"; equivalent: TOST, the larger of the two. margin > 0.
double shift_at_least_p(const std::vector<double>& a, const std::vector<double>& b,
                        double margin);
double shift_at_most_p(const std::vector<double>& a, const std::vector<double>& b,
                       double margin);
double shift_equivalence_p(const std::vector<double>& a, const std::vector<double>& b,
                           double margin);

// Newcombe's hybrid score interval for pa - pb (Newcombe 1998, Stat. Med. 17:873-890,
// method 10, from Wilson's interval of each proportion), at the two-sided `confidence`.
struct ProportionDifference {
  double estimate = 0, low = 0, high = 0;
};
ProportionDifference newcombe_interval(int yes_a, int n_a, int yes_b, int n_b, double confidence);

// One-sided p-values for proportions by inverting that interval: the level alpha at which
// the one-sided (1 - alpha) bound just reaches the margin. at_least: H0 "pa - pb <= -margin";
// at_most: H0 "pa - pb >= +margin"; equivalent: the larger of the two.
double proportion_at_least_p(int yes_a, int n_a, int yes_b, int n_b, double margin);
double proportion_at_most_p(int yes_a, int n_a, int yes_b, int n_b, double margin);
double proportion_equivalence_p(int yes_a, int n_a, int yes_b, int n_b, double margin);

// The median with its distribution-free interval [x(k), x(n + 1 - k)] between order
// statistics, k the largest count with P(Binomial(n, 1/2) <= k - 1) <= (1 - confidence) / 2
// (Hollander, Wolfe & Chicken, section 3.6); `coverage` is the interval's exact level. Too
// small a sample for any such interval leaves it empty. x must be non-empty.
struct MedianEstimate {
  struct Interval {
    double low = 0, high = 0;
  };
  double median = 0;
  std::optional<Interval> interval;
  double coverage = 0;
};
MedianEstimate median_interval(std::vector<double> x, double confidence = 0.95);

}  // namespace testbed
