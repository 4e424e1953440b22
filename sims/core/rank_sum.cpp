#include "core/rank_sum.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace testbed {

namespace {

// P(U <= u) under the null for samples of na and nb without ties: the number of
// arrangements with U = k satisfies f(na, nb, k) = f(na - 1, nb, k - nb) + f(na, nb - 1, k).
double exact_lower_tail(int na, int nb, double u) {
  const int max_u = na * nb;
  // counts[i][k] for the current nb column, built up over nb.
  std::vector<std::vector<double>> prev(static_cast<std::size_t>(na) + 1),
      cur(static_cast<std::size_t>(na) + 1);
  for (int i = 0; i <= na; ++i) prev[static_cast<std::size_t>(i)] = {1.0};  // nb = 0: U = 0
  for (int j = 1; j <= nb; ++j) {
    cur[0] = {1.0};
    for (int i = 1; i <= na; ++i) {
      std::vector<double> f(static_cast<std::size_t>(i * j) + 1, 0.0);
      const auto& left = cur[static_cast<std::size_t>(i - 1)];  // (i - 1, j), shifted by j
      const auto& up = prev[static_cast<std::size_t>(i)];       // (i, j - 1)
      for (std::size_t k = 0; k < up.size(); ++k) f[k] += up[k];
      for (std::size_t k = 0; k < left.size(); ++k) f[k + static_cast<std::size_t>(j)] += left[k];
      cur[static_cast<std::size_t>(i)] = std::move(f);
    }
    std::swap(prev, cur);
  }
  const std::vector<double>& f = prev[static_cast<std::size_t>(na)];
  const double total = std::accumulate(f.begin(), f.end(), 0.0);
  double below = 0.0;
  for (int k = 0; k <= max_u && k <= static_cast<int>(std::floor(u + 1e-9)); ++k)
    below += f[static_cast<std::size_t>(k)];
  return below / total;
}

}  // namespace

RankSumResult wilcoxon_rank_sum(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("wilcoxon_rank_sum: empty sample");
  const std::size_t na = a.size(), nb = b.size(), n = na + nb;
  std::vector<std::pair<double, int>> all;
  for (double x : a) all.emplace_back(x, 0);
  for (double x : b) all.emplace_back(x, 1);
  std::sort(all.begin(), all.end());
  RankSumResult r;
  double tie_term = 0.0;  // sum of t^3 - t over groups of ties
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && all[j].first == all[i].first) ++j;
    const double t = static_cast<double>(j - i), midrank = 0.5 * static_cast<double>(i + 1 + j);
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second == 0) r.w += midrank;
    tie_term += t * t * t - t;
    i = j;
  }
  const double dna = static_cast<double>(na), dnb = static_cast<double>(nb);
  r.u = r.w - dna * (dna + 1) / 2;
  const double mean_u = dna * dnb / 2;
  if (tie_term == 0.0 && na * nb <= 2500) {
    r.exact = true;
    // Two-sided: twice the smaller tail (the null distribution of U is symmetric).
    const double lower = exact_lower_tail(static_cast<int>(na), static_cast<int>(nb),
                                          std::min(r.u, dna * dnb - r.u));
    r.p = std::min(1.0, 2 * lower);
    return r;
  }
  const double dn = static_cast<double>(n);
  const double var = dna * dnb / 12 * ((dn + 1) - tie_term / (dn * (dn - 1)));
  if (var <= 0) return r;  // every value equal: no evidence either way
  const double d = std::abs(r.u - mean_u);
  r.z = (r.u > mean_u ? 1 : -1) * std::max(0.0, d - 0.5) / std::sqrt(var);
  r.p = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));
  return r;
}

double sign_test_p(int above, int below) {
  if (above < 0 || below < 0) throw std::invalid_argument("sign_test_p: negative count");
  const int n = above + below, k = std::min(above, below);
  if (n == 0 || 2 * k == n) return 1.0;
  // P(X <= k) for X ~ Binomial(n, 1/2), each term C(n, i) / 2^n in logs (2^-n underflows
  // past n = 1074).
  double tail = 0.0;
  for (int i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     n * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return p[x] < p[y]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[order[k]]));
    adjusted[order[k]] = running;
  }
  return adjusted;
}

}  // namespace testbed
