#pragma once
// What `testbed report` writes for one task's experiments beside the common parts (the
// runs table, learning curves, rank-sum comparisons): one ReportTask per task, in its own
// file (*_report.cpp) for its line in trajectory/task_list.hpp, found by find_report_task.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/report/claim_measures.hpp"
#include "app/report/report_kit.hpp"
#include "core/config.hpp"
#include "core/registry.hpp"
#include "trajectory/task_list.hpp"

namespace testbed::cli {

struct ReportTask {
  std::string_view name;  // the task's, as in its line of trajectory/task_list.hpp
  // The learning curves' y axis.
  const char* fitness_label = "best host's fitness";
  // The task's tables for report.md; adds the measures they show to `measures`.
  std::string (*tables)(const ExperimentResults& e, Measures& measures) = nullptr;
  // The task's plots, added to the script and to `plots`; nullptr: the tables' alone.
  void (*plots)(const ExperimentResults& e, Script& gp, std::vector<Plot>& plots) = nullptr;
  // Whether two configurations are compared (nullptr: every pair).
  bool (*comparable)(const std::string& a, const std::string& b) = nullptr;
  // A run's trained field side (keepaway), read from its config; nullptr: none.
  double (*trained_field)(ConfigReader& reader) = nullptr;
  // The measures `report --claims` may name on its experiments (claim_measures.hpp).
  std::span<const MeasureInfo> claim_measures = {};
};

// Every task's report part, in trajectory/task_list.hpp's order, then any a task added
// while the program started (Registry::add).
Registry<ReportTask>& report_registry();
inline std::span<const ReportTask* const> report_tasks() { return report_registry().all(); }
// The report part of the task called `name` (an experiment's task), or nullptr: a task
// may have none, and its experiments get the common parts alone.
inline const ReportTask* find_report_task(std::string_view name) {
  return report_registry().find(name);
}

// kKeepawayReport, ...: each task's, defined in src/app/report/<task>_report.cpp.
#define TESTBED_DECLARE_REPORT(name, Name, id) extern const ReportTask k##Name##Report;
TESTBED_TASKS(TESTBED_DECLARE_REPORT)
#undef TESTBED_DECLARE_REPORT

}  // namespace testbed::cli
