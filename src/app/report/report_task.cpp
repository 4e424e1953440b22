#include "app/report/report_task.hpp"

#include "core/registry.hpp"

namespace testbed::cli {

namespace {
Registry<ReportTask>& registry() {
#define TESTBED_REPORT(name, Name, id) &k##Name##Report,
  static Registry<ReportTask> reports{TESTBED_TASKS(TESTBED_REPORT)};
#undef TESTBED_REPORT
  return reports;
}
}  // namespace

std::span<const ReportTask* const> report_tasks() { return registry().all(); }

const ReportTask* find_report_task(std::string_view name) { return registry().find(name); }

void add_report_task(const ReportTask& report) { registry().add(report); }

}  // namespace testbed::cli
