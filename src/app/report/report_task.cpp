#include "app/report/report_task.hpp"

namespace testbed::cli {

#define TESTBED_REPORT(name, Name, id) &k##Name##Report,
TESTBED_LIST_REGISTRY(Registry<ReportTask>, report_registry, TESTBED_TASKS, TESTBED_REPORT)
#undef TESTBED_REPORT

}  // namespace testbed::cli
