#include "core/equivalence.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rank_sum.hpp"

namespace testbed {

namespace {

void check_margin(double margin) {
  if (!(margin > 0 && std::isfinite(margin)))
    throw std::invalid_argument("equivalence: the margin must be a positive number");
}

// Wilson's score interval of yes / n at the normal quantile z.
std::pair<double, double> wilson(int yes, int n, double z) {
  const double dn = n, p = yes / dn, z2 = z * z;
  const double centre = (p + z2 / (2 * dn)) / (1 + z2 / dn);
  const double half = z / (1 + z2 / dn) * std::sqrt(p * (1 - p) / dn + z2 / (4 * dn * dn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

// Newcombe's bounds at the normal quantile z (each one-sided at level P(Z > z)). A
// negative z (a level above 1/2) swaps them, so that each bound is monotone in z: the
// lower bound at level 1 - alpha is the upper bound at level alpha.
ProportionDifference newcombe_at(int yes_a, int n_a, int yes_b, int n_b, double z_signed) {
  const double z = std::abs(z_signed);
  if (n_a < 1 || n_b < 1 || yes_a < 0 || yes_b < 0 || yes_a > n_a || yes_b > n_b)
    throw std::invalid_argument("newcombe_interval: counts out of range");
  const double pa = static_cast<double>(yes_a) / n_a, pb = static_cast<double>(yes_b) / n_b;
  const auto [la, ua] = wilson(yes_a, n_a, z);
  const auto [lb, ub] = wilson(yes_b, n_b, z);
  ProportionDifference d;
  d.estimate = pa - pb;
  d.low = d.estimate - std::sqrt((pa - la) * (pa - la) + (ub - pb) * (ub - pb));
  d.high = d.estimate + std::sqrt((ua - pa) * (ua - pa) + (pb - lb) * (pb - lb));
  if (z_signed < 0) std::swap(d.low, d.high);
  return d;
}

// The one-sided level at which `bound(z)` crosses `target`: the lower bound falls and the
// upper bound rises with z, so bisect on z and return P(Z > z*). Where the estimate itself
// lies beyond the target the level is 1/2 or more (z* < 0).
template <typename Bound>
double level_where(Bound bound, double target, bool lower) {
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double b = bound(mid);
    const bool past = lower ? b < target : b > target;  // the bound has crossed the target
    (past ? hi : lo) = mid;
  }
  return normal_upper_tail(0.5 * (lo + hi));
}

}  // namespace

double shift_at_least_p(const std::vector<double>& a, const std::vector<double>& b,
                        double margin) {
  check_margin(margin);
  return wilcoxon_rank_sum(a, b, -margin, Tail::greater).p;
}

double shift_at_most_p(const std::vector<double>& a, const std::vector<double>& b,
                       double margin) {
  check_margin(margin);
  return wilcoxon_rank_sum(a, b, margin, Tail::less).p;
}

double shift_equivalence_p(const std::vector<double>& a, const std::vector<double>& b,
                           double margin) {
  return std::max(shift_at_least_p(a, b, margin), shift_at_most_p(a, b, margin));
}

ProportionDifference newcombe_interval(int yes_a, int n_a, int yes_b, int n_b,
                                       double confidence) {
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("newcombe_interval: confidence must lie in (0, 1)");
  return newcombe_at(yes_a, n_a, yes_b, n_b, normal_upper_quantile((1 - confidence) / 2));
}

double proportion_at_least_p(int yes_a, int n_a, int yes_b, int n_b, double margin) {
  check_margin(margin);
  return level_where([&](double z) { return newcombe_at(yes_a, n_a, yes_b, n_b, z).low; },
                     -margin, true);
}

double proportion_at_most_p(int yes_a, int n_a, int yes_b, int n_b, double margin) {
  check_margin(margin);
  return level_where([&](double z) { return newcombe_at(yes_a, n_a, yes_b, n_b, z).high; },
                     margin, false);
}

double proportion_equivalence_p(int yes_a, int n_a, int yes_b, int n_b, double margin) {
  return std::max(proportion_at_least_p(yes_a, n_a, yes_b, n_b, margin),
                  proportion_at_most_p(yes_a, n_a, yes_b, n_b, margin));
}

MedianEstimate median_interval(std::vector<double> x, double confidence) {
  if (x.empty()) throw std::invalid_argument("median_interval: empty sample");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("median_interval: confidence must lie in (0, 1)");
  std::sort(x.begin(), x.end());
  const int n = static_cast<int>(x.size());
  MedianEstimate m;
  m.median = n % 2 ? x[static_cast<std::size_t>(n / 2)]
                   : 0.5 * (x[static_cast<std::size_t>(n / 2 - 1)] + x[static_cast<std::size_t>(n / 2)]);
  const double tail = (1 - confidence) / 2;
  // P(B <= k - 1) for B ~ Binomial(n, 1/2), accumulated while it stays within the tail;
  // the slack keeps a tail of exactly the level (as 1 - 0.9 leaves it) inside.
  double below = 0.0;
  int k = 0;
  while (k < n) {
    const double term = std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) -
                                 std::lgamma(n - k + 1.0) - n * std::log(2.0));
    if (below + term > tail + 1e-12) break;
    below += term;
    ++k;
  }
  if (k >= 1 && 2 * k <= n + 1) {
    m.interval = {x[static_cast<std::size_t>(k - 1)], x[static_cast<std::size_t>(n - k)]};
    m.coverage = 1 - 2 * below;
  }
  return m;
}

}  // namespace testbed
