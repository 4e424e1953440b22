// The rank-sum table of report.md on runs whose values are set by hand: each row carries
// the Hodges-Lehmann shift of A - B with its 95 % interval.
#include "app/report/report_markdown.hpp"

#include <gtest/gtest.h>

namespace testbed::cli {
namespace {

// Eight keepaway runs each of "div" (final champions 20..27 s) and "plain" (10..17 s).
ExperimentResults two_configurations() {
  ExperimentResults e;
  e.name = "batch";
  e.task = "keepaway";
  e.scale = 1;
  e.runs_per_config = 8;
  e.configs = {"div", "plain"};
  e.algorithm_of = {{"div", "sbb"}, {"plain", "sbb"}};
  for (int i = 0; i < 8; ++i)
    for (const auto& [config, final] : {std::pair{"div", 20.0 + i}, std::pair{"plain", 10.0 + i}}) {
      RunResult r;
      r.name = r.config = config;
      r.finished = true;
      r.trained_field = 20;
      r.champions = {{2, 250, final, 0.5}};
      e.runs.push_back(r);
    }
  return e;
}

TEST(ReportMarkdown, EachRankSumRowGivesTheShiftWithItsInterval) {
  const std::string md = report_markdown(two_configurations(), {});
  const auto table = md.find("| shift A - B [95 %] |");
  ASSERT_NE(table, std::string::npos) << md;
  // The 64 differences are 10 + (i - j): shift 10; the exact interval of 8 against 8
  // (C = 14, rank_sum_test.cpp) runs from 7 to 13.
  const auto row =
      md.find("| div | plain | 23.50 | 13.50 | +10.00 [+7.00, +13.00] | 8 / 8 |", table);
  EXPECT_NE(row, std::string::npos) << md.substr(table);
}

// Issue 31: runs brought into a batch from another build's are named with their build.
TEST(ReportMarkdown, RunsOfAnotherBuildAreCountedByBuild) {
  ExperimentResults e = two_configurations();
  e.commit = "c4f4e8407f05d68dbb0d655b76df554cf530e4f0";
  EXPECT_EQ(report_markdown(e, {}).find("other builds"), std::string::npos);
  for (std::size_t i = 0; i < e.runs.size(); ++i)
    e.runs[i].commit = i < 6 ? "69396504afb0597f317fb870c9a315a973212da2" : e.commit;
  EXPECT_NE(report_markdown(e, {}).find("- Finished runs written by other builds: 6 by 6939650\n"),
            std::string::npos);
}

}  // namespace
}  // namespace testbed::cli
