#pragma once
// Five-number summaries for the report's box plots and tables.
#include <vector>

namespace testbed::cli {

struct FiveNumbers {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
  double mean = 0, se = 0;  // the mean over the sample and its standard error
  std::size_t n = 0;
};

// Quartiles by linear interpolation between order statistics (Hyndman & Fan type 7, the
// default of R and NumPy); `v` must be non-empty.
FiveNumbers five_numbers(std::vector<double> v);

}  // namespace testbed::cli
