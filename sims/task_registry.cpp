#include "sims/task_registry.hpp"

#include <string_view>
#include <vector>

#include "core/names.hpp"
#include "trajectory/task_list.hpp"

namespace testbed {

const std::vector<const TaskInfo*>& registered_tasks() {
#define TESTBED_TASK_INFO(name, Name, id) &k##Name##Task,
  static const std::vector<const TaskInfo*> tasks{TESTBED_TASKS(TESTBED_TASK_INFO)};
#undef TESTBED_TASK_INFO
  return tasks;
}

const TaskInfo* find_task(std::string_view name) {
  for (const TaskInfo* t : registered_tasks())
    if (t->name == name) return t;
  return nullptr;
}

std::map<std::string, ConfigReader::Value> task_defaults(const TaskInfo& task) {
  const Config empty = Config::parse("", "defaults");
  ConfigReader reader(empty);
  task.read(reader);
  return reader.resolved();
}

std::string task_names() {
  std::vector<std::string_view> names;
  for (const TaskInfo* t : registered_tasks()) names.push_back(t->name);
  return joined(names);
}

}  // namespace testbed
