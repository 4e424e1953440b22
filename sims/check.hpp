#pragma once
// One check of a cross-validation suite: a measured statistic, its bound and where the
// bound comes from. Every suite (`testbed crossval acrobot|keepaway`) reports these.
#include <string>

#include "core/json_file.hpp"

namespace testbed {

struct Check {
  enum class Op { at_most, at_least, within, exceeds };
  std::string name;
  double value = 0.0;
  Op op = Op::at_most;
  double bound = 0.0;     // at_most, at_least, exceeds; lower end for within
  double bound_hi = 0.0;  // upper end for within
  std::string source;     // where the bound comes from
  std::string detail;     // the numbers behind the value, for people

  bool pass() const;
  std::string bound_text() const;  // e.g. "<= 1e-09", "in [14, 18]"
};

Json to_json(const Check& c);

// A check that `value` is at most `bound` / within [lo, hi].
Check at_most(std::string name, double value, double bound, std::string source,
              std::string detail = "");
Check within(std::string name, double value, double lo, double hi, std::string source,
             std::string detail = "");

}  // namespace testbed
