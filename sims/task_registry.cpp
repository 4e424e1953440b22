#include "sims/task_registry.hpp"

#include <string_view>
#include <vector>

#include "core/names.hpp"
#include "core/registry.hpp"
#include "trajectory/task_ids.hpp"
#include "trajectory/task_list.hpp"

namespace testbed {

namespace {
#define TESTBED_TASK_INFO(name, Name, id) &k##Name##Task,
TESTBED_LIST_REGISTRY(Registry<TaskInfo>, registry, TESTBED_TASKS, TESTBED_TASK_INFO)
#undef TESTBED_TASK_INFO
}  // namespace

const std::vector<const TaskInfo*>& registered_tasks() { return registry().all(); }

const TaskInfo* find_task(std::string_view name) { return registry().find(name); }

void add_task(const TaskInfo& task) {
  registry().add(task);
  add_task_id(task.name, task.id);
}

std::map<std::string, ConfigReader::Value> task_defaults(const TaskInfo& task) {
  const Config empty = Config::parse("", "defaults");
  ConfigReader reader(empty);
  task.read(reader);
  return reader.resolved();
}

std::string task_names() { return joined(registry().names()); }

}  // namespace testbed
