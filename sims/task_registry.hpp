#pragma once
// The tasks this build has, by name: id, a one-line card, the config keys each reads
// with their defaults (`testbed tasks`) and a factory of the Task a config describes (the
// Python environments'); the task names policy files, eval and render accept. Which tasks
// there are is trajectory/task_list.hpp's one list; each task's entry is defined in its
// folder (sims/<task>/registration.cpp).
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"
#include "sims/task.hpp"
#include "trajectory/task_list.hpp"

namespace testbed {

// A named set of start-state vectors that a task's episodes reset from (Episode::reset's
// `start`), such as a benchmark's generalisation starts.
struct StartSet {
  std::string name;   // "generalisation"
  std::string about;  // one line: what the starts are and where they come from
  std::vector<std::vector<double>> starts;
};

struct TaskInfo {
  std::string_view name;     // "keepaway"
  std::string_view id;       // "keepaway-v2" (trajectory/task_ids.hpp)
  std::string_view summary;  // one line
  // Reads the task's keys from a config (defaults for the ones not given).
  void (*read)(ConfigReader& config) = nullptr;
  // The task its keys in `config` describe (read as `read` does).
  std::unique_ptr<Task> (*make_task)(ConfigReader& config) = nullptr;
  // The task's named start sets; nullptr when its episodes start only from their own
  // start (keepaway's are placed by the episode's random stream).
  std::vector<StartSet> (*start_sets)() = nullptr;
  // A start drawn as training draws its random starts (the acrobot's point population),
  // from `rng`; nullptr when the task has none.
  std::vector<double> (*draw_start)(Rng& rng) = nullptr;
};

// The tasks of trajectory/task_list.hpp's list, in its order, then any added.
const std::vector<const TaskInfo*>& registered_tasks();
// Adds a task outside the list (one that registers itself while the program starts, such
// as a test fixture's), and its id; `task` must outlive the program.
void add_task(const TaskInfo& task);
// The task named `name`, or nullptr.
const TaskInfo* find_task(std::string_view name);
// "keepaway, acrobot": for messages that list what is allowed.
std::string task_names();
// Every config key the task reads, with its default (`testbed tasks`, Python's tasks()).
std::map<std::string, ConfigReader::Value> task_defaults(const TaskInfo& task);

#define TESTBED_DECLARE_TASK_INFO(name, Name, id) extern const TaskInfo k##Name##Task;
TESTBED_TASKS(TESTBED_DECLARE_TASK_INFO)
#undef TESTBED_DECLARE_TASK_INFO

}  // namespace testbed
