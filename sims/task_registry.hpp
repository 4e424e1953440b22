#pragma once
// The tasks this build has, by name: id, a one-line card and the config keys each reads
// with their defaults (`testbed tasks`), and the task names policy files, eval and render
// accept. The layers above list the same tasks in the same order with their own parts:
// training in evolve/run/training_tasks.cpp, the command line in
// src/app/task_commands.cpp (tests/app/task_registries_test.cpp checks all three agree).
#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"

namespace testbed {

struct TaskInfo {
  std::string_view name;     // "keepaway"
  std::string_view id;       // "keepaway-v2" (trajectory/task_ids.hpp)
  std::string_view summary;  // one line
  // Reads the task's keys from a config (defaults for the ones not given).
  void (*read)(ConfigReader& config) = nullptr;
};

const std::vector<TaskInfo>& registered_tasks();
// The task named `name`, or nullptr.
const TaskInfo* find_task(std::string_view name);
// "keepaway, acrobot": for messages that list what is allowed.
std::string task_names();

}  // namespace testbed
