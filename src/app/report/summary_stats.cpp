#include "app/report/summary_stats.hpp"

#include <algorithm>
#include <cmath>

namespace testbed::cli {

namespace {
double quantile(const std::vector<double>& sorted, double q) {
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}
}  // namespace

FiveNumbers five_numbers(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  FiveNumbers f;
  f.n = v.size();
  f.min = v.front();
  f.max = v.back();
  f.q1 = quantile(v, 0.25);
  f.median = quantile(v, 0.5);
  f.q3 = quantile(v, 0.75);
  double sum = 0, sq = 0;
  for (double x : v) sum += x;
  f.mean = sum / static_cast<double>(f.n);
  for (double x : v) sq += (x - f.mean) * (x - f.mean);
  f.se = f.n > 1 ? std::sqrt(sq / static_cast<double>(f.n - 1) / static_cast<double>(f.n)) : 0.0;
  return f;
}

}  // namespace testbed::cli
