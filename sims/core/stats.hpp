#pragma once
// Small statistics shared by benchmarks and reports.
#include <algorithm>
#include <vector>

namespace testbed {

// Median of `v` (the mean of the two middle values for an even count); v must be non-empty.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace testbed
