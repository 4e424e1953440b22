#include "app/report/report_task.hpp"

namespace testbed::cli {

std::span<const std::pair<std::string_view, const ReportTask*>> report_tasks() {
#define TESTBED_REPORT(task, Name, id) {#task, &k##Name##Report},
  static const std::pair<std::string_view, const ReportTask*> kAll[] = {
      TESTBED_TASKS(TESTBED_REPORT)};
#undef TESTBED_REPORT
  return kAll;
}

const ReportTask* find_report_task(std::string_view name) {
  for (const auto& [task, report] : report_tasks())
    if (task == name) return report;
  return nullptr;
}

}  // namespace testbed::cli
