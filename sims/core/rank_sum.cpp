#include "core/rank_sum.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace testbed {

namespace {

// The null distribution of U for samples of na and nb without ties, P(U = k) for k = 0 ..
// na nb: the number of arrangements with U = k satisfies f(na, nb, k) = f(na - 1, nb, k -
// nb) + f(na, nb - 1, k).
std::vector<double> exact_null_distribution(int na, int nb) {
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
  std::vector<double> f = std::move(prev[static_cast<std::size_t>(na)]);
  const double total = std::accumulate(f.begin(), f.end(), 0.0);
  for (double& x : f) x /= total;
  return f;
}

// P(U <= u) under the null, without ties.
double exact_lower_tail(int na, int nb, double u) {
  const std::vector<double> f = exact_null_distribution(na, nb);
  double below = 0.0;
  for (int k = 0; k < static_cast<int>(f.size()) && k <= static_cast<int>(std::floor(u + 1e-9));
       ++k)
    below += f[static_cast<std::size_t>(k)];
  return below;
}

// The exact null distribution applies (no ties in the pooled sample) and is small enough.
bool exact_applies(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() * b.size() > 2500) return false;
  std::vector<double> all(a);
  all.insert(all.end(), b.begin(), b.end());
  std::sort(all.begin(), all.end());
  return std::adjacent_find(all.begin(), all.end()) == all.end();
}

}  // namespace

double normal_upper_tail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

double normal_upper_quantile(double tail) {
  if (!(tail > 0 && tail < 1)) throw std::invalid_argument("normal_upper_quantile: tail in (0, 1)");
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (normal_upper_tail(mid) > tail ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

RankSumResult wilcoxon_rank_sum(const std::vector<double>& a, const std::vector<double>& b) {
  return wilcoxon_rank_sum(a, b, 0.0, Tail::two_sided);
}

RankSumResult wilcoxon_rank_sum(const std::vector<double>& a_in, const std::vector<double>& b,
                                double mu, Tail tail) {
  if (a_in.empty() || b.empty()) throw std::invalid_argument("wilcoxon_rank_sum: empty sample");
  std::vector<double> a(a_in);
  for (double& x : a) x -= mu;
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
  if (exact_applies(a, b)) {
    r.exact = true;
    const int ia = static_cast<int>(na), ib = static_cast<int>(nb);
    // P(U >= u) = P(U <= na nb - u): the null distribution of U is symmetric.
    const double lower = exact_lower_tail(ia, ib, r.u);
    const double upper = exact_lower_tail(ia, ib, dna * dnb - r.u);
    r.p = tail == Tail::greater ? upper
          : tail == Tail::less  ? lower
                                : std::min(1.0, 2 * std::min(lower, upper));
    return r;
  }
  const double dn = static_cast<double>(n);
  const double var = dna * dnb / 12 * ((dn + 1) - tie_term / (dn * (dn - 1)));
  if (var <= 0) {  // every value equal: no evidence either way
    r.p = tail == Tail::two_sided ? 1.0 : 0.5;
    return r;
  }
  const double d = r.u - mean_u;
  if (tail == Tail::two_sided) {
    r.z = (d > 0 ? 1 : -1) * std::max(0.0, std::abs(d) - 0.5) / std::sqrt(var);
    r.p = std::min(1.0, 2 * normal_upper_tail(std::abs(r.z)));
  } else if (tail == Tail::greater) {
    r.z = (d - 0.5) / std::sqrt(var);
    r.p = normal_upper_tail(r.z);
  } else {
    r.z = (d + 0.5) / std::sqrt(var);
    r.p = normal_upper_tail(-r.z);
  }
  return r;
}

ShiftEstimate hodges_lehmann_shift(const std::vector<double>& a, const std::vector<double>& b,
                                   double confidence) {
  if (a.empty() || b.empty()) throw std::invalid_argument("hodges_lehmann_shift: empty sample");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("hodges_lehmann_shift: confidence must lie in (0, 1)");
  std::vector<double> d;
  d.reserve(a.size() * b.size());
  for (double x : a)
    for (double y : b) d.push_back(x - y);
  std::sort(d.begin(), d.end());
  const std::size_t n = d.size();
  ShiftEstimate s;
  s.estimate = n % 2 ? d[n / 2] : 0.5 * (d[n / 2 - 1] + d[n / 2]);
  const double tail = (1 - confidence) / 2;
  long c = 0;  // the count C of the interval [D(C), D(n + 1 - C)], 1-based
  if (exact_applies(a, b)) {
    s.exact = true;
    const std::vector<double> f =
        exact_null_distribution(static_cast<int>(a.size()), static_cast<int>(b.size()));
    // P(U < c); the slack keeps a level like 0.1 / 2, which 1 - 0.9 leaves just under 0.05,
    // from losing a tail probability of exactly 1/20.
    double below = 0.0;
    while (c < static_cast<long>(f.size()) &&
           below + f[static_cast<std::size_t>(c)] <= tail + 1e-12)
      below += f[static_cast<std::size_t>(c++)];
  } else {
    const double dn = static_cast<double>(n);
    const double spread = std::sqrt(dn * static_cast<double>(a.size() + b.size() + 1) / 12);
    c = std::lround(dn / 2 - normal_upper_quantile(tail) * spread);
  }
  if (c >= 1 && static_cast<std::size_t>(c) <= (n + 1) / 2)
    s.interval = {d[static_cast<std::size_t>(c - 1)], d[n - static_cast<std::size_t>(c)]};
  return s;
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
