// The claims' statistics against R (issue 31): tests/data/stats/r_reference.tsv holds what
// R 4.2's wilcox.test, binom.test and p.adjust compute, and the TOST, Newcombe and median
// intervals written there from their definitions (make_reference.R, beside it). Tolerances:
// exact p-values and order statistics are the same sums and the same data, so 1e-12
// relative (summation order); normal tails 1e-10 (erfc against R's pnorm, both near double
// precision); the inverted Newcombe levels 1e-8 (two bisections, R's to 1e-13 in z).
#include "core/equivalence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/rank_sum.hpp"

namespace testbed {
namespace {

using Values = std::vector<double>;
// case -> quantity -> values
using Reference = std::map<std::string, std::map<std::string, Values>>;

Reference load_reference() {
  const std::string file = std::string(TESTBED_SOURCE_DIR) + "/tests/data/stats/r_reference.tsv";
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  Reference r;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string name, quantity, list;
    std::getline(fields, name, '\t');
    std::getline(fields, quantity, '\t');
    std::getline(fields, list);
    std::istringstream items(list);
    for (std::string item; std::getline(items, item, ',');)
      r[name][quantity].push_back(std::stod(item));
  }
  return r;
}

const Reference& reference() {
  static const Reference r = load_reference();
  return r;
}

double one(const std::string& name, const std::string& quantity) {
  const auto& values = reference().at(name).at(quantity);
  EXPECT_EQ(values.size(), 1u) << name << " " << quantity;
  return values.at(0);
}

bool has(const std::string& name, const std::string& quantity) {
  return reference().at(name).count(quantity) != 0;
}

void expect_near_relative(double ours, double r, double tolerance, const std::string& what) {
  EXPECT_LE(std::abs(ours - r), tolerance * std::max(std::abs(r), 1e-300)) << what << ": ours "
                                                                           << ours << ", R " << r;
}

class AgainstR : public ::testing::TestWithParam<std::string> {};

TEST_P(AgainstR, RankSumTostShiftAndMedianAgree) {
  const std::string name = GetParam();
  const Values& a = reference().at(name).at("a");
  const Values& b = reference().at(name).at("b");
  const double margin = one(name, "margin");
  const RankSumResult two = wilcoxon_rank_sum(a, b);
  const double tol = two.exact ? 1e-12 : 1e-10;
  EXPECT_DOUBLE_EQ(two.u, one(name, "w"));
  expect_near_relative(two.p, one(name, "two_sided_p"), tol, "two-sided p");
  expect_near_relative(shift_at_least_p(a, b, margin), one(name, "at_least_p"), 1e-10,
                       "at-least p");
  expect_near_relative(shift_at_most_p(a, b, margin), one(name, "at_most_p"), 1e-10,
                       "at-most p");
  expect_near_relative(shift_equivalence_p(a, b, margin), one(name, "tost_p"), 1e-10, "TOST p");
  if (has(name, "shift")) {
    const ShiftEstimate s = hodges_lehmann_shift(a, b, 0.95);
    ASSERT_TRUE(s.exact);
    ASSERT_TRUE(s.interval);
    expect_near_relative(s.estimate, one(name, "shift"), 1e-12, "shift");
    expect_near_relative(s.interval->low, one(name, "shift_low"), 1e-12, "shift low");
    expect_near_relative(s.interval->high, one(name, "shift_high"), 1e-12, "shift high");
  }
  const MedianEstimate m = median_interval(a, 0.95);
  EXPECT_EQ(m.median, one(name, "median"));
  ASSERT_EQ(m.interval.has_value(), has(name, "median_low")) << name;
  if (m.interval) {
    EXPECT_EQ(m.interval->low, one(name, "median_low"));
    EXPECT_EQ(m.interval->high, one(name, "median_high"));
    expect_near_relative(m.coverage, one(name, "median_coverage"), 1e-12, "coverage");
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, AgainstR,
                         ::testing::Values("untied", "small", "counts", "failures"));

TEST(AgainstR, SignTestAndHolmAgree) {
  int cases = 0;
  for (const auto& [name, q] : reference()) {
    if (name.rfind("sign_", 0) != 0) continue;
    const Values& c = q.at("counts");
    expect_near_relative(sign_test_p(static_cast<int>(c[0]), static_cast<int>(c[1])),
                         q.at("p").at(0), 1e-12, name);
    ++cases;
  }
  EXPECT_EQ(cases, 6);
  const std::vector<double> adjusted = holm_adjust(reference().at("holm").at("p"));
  const Values& r = reference().at("holm").at("adjusted");
  ASSERT_EQ(adjusted.size(), r.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    expect_near_relative(adjusted[i], r[i], 1e-12, "Holm " + std::to_string(i));
}

TEST(AgainstR, NewcombeIntervalAndItsEquivalencePValuesAgree) {
  int cases = 0;
  for (const auto& [name, q] : reference()) {
    if (name.rfind("prop_", 0) != 0) continue;
    const Values& c = q.at("counts");
    const int ya = static_cast<int>(c[0]), na = static_cast<int>(c[1]);
    const int yb = static_cast<int>(c[2]), nb = static_cast<int>(c[3]);
    const ProportionDifference d = newcombe_interval(ya, na, yb, nb, 0.95);
    EXPECT_NEAR(d.low, q.at("low").at(0), 1e-12) << name;
    EXPECT_NEAR(d.high, q.at("high").at(0), 1e-12) << name;
    expect_near_relative(proportion_at_least_p(ya, na, yb, nb, 0.15), q.at("at_least_p").at(0),
                         1e-8, name + " at least");
    expect_near_relative(proportion_at_most_p(ya, na, yb, nb, 0.15), q.at("at_most_p").at(0),
                         1e-8, name + " at most");
    ++cases;
  }
  EXPECT_EQ(cases, 5);
}

// What the definitions promise, beside R: TOST is the larger one-sided p, and a margin
// wider than any difference between the samples makes equivalence certain in both tests.
TEST(Equivalence, WideMarginsShowEquivalenceAndTheTostIsTheLargerSide) {
  const Values a{10, 11, 12, 13, 14, 15}, b{10.5, 11.5, 12.5, 13.5, 14.5, 15.5};
  EXPECT_EQ(shift_equivalence_p(a, b, 1.0),
            std::max(shift_at_least_p(a, b, 1.0), shift_at_most_p(a, b, 1.0)));
  EXPECT_LT(shift_equivalence_p(a, b, 100.0), 0.01);
  EXPECT_GT(shift_equivalence_p(a, b, 0.01), 0.5);
  EXPECT_LT(proportion_equivalence_p(20, 20, 20, 20, 0.5), 1e-4);  // 3.9e-6
  EXPECT_THROW(shift_at_least_p(a, b, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace testbed
