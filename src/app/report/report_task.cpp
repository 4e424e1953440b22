#include "app/report/report_task.hpp"

namespace testbed::cli {

const ReportTask* find_report_task(std::string_view name) {
#define TESTBED_REPORT(task, Name, id) \
  if (name == #task) return &k##Name##Report;
  TESTBED_TASKS(TESTBED_REPORT)
#undef TESTBED_REPORT
  return nullptr;
}

}  // namespace testbed::cli
