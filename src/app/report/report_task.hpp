#pragma once
// What `testbed report` writes for one task's experiments beside the common parts (the
// runs table, learning curves, rank-sum comparisons): one ReportTask per task, in its own
// file (*_report.cpp), reached through the task's TaskCommands (app/task_commands.hpp).
#include <string>
#include <vector>

#include "app/report/report_kit.hpp"
#include "core/config.hpp"

namespace testbed::cli {

struct ReportTask {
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
};

extern const ReportTask kKeepawayReport;
extern const ReportTask kAcrobotReport;
extern const ReportTask kDoublePoleReport;

}  // namespace testbed::cli
