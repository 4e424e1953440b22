#pragma once
// The tasks' versioned ids (Gymnasium's "name-vN"), recorded in policy files, trajectories
// and results, from the one list of tasks (trajectory/task_list.hpp). A task's version
// is bumped when a rule changes what an episode means, so a
// policy or a figure names the rules it was made under; each task's card holds its
// version history (sims/keepaway/episode.hpp, sims/acrobot/episode.hpp,
// sims/doublepole/episode.hpp).
#include <string>
#include <string_view>

#include "core/json_file.hpp"
#include "trajectory/task_list.hpp"

namespace testbed {

// kKeepawayTaskId, kAcrobotTaskId, ...: each task's current id.
#define TESTBED_TASK_ID(name, Name, id) inline constexpr std::string_view k##Name##TaskId = id;
TESTBED_TASKS(TESTBED_TASK_ID)
#undef TESTBED_TASK_ID

// The current id of a task by its name; empty for another name.
constexpr std::string_view task_id(std::string_view task) {
#define TESTBED_MATCH_TASK(name, Name, id) \
  if (task == #name) return id;
  TESTBED_TASKS(TESTBED_MATCH_TASK)
#undef TESTBED_MATCH_TASK
  return "";
}

// Whether `id` names a version of `task`, this build's or an older one: the current id
// with its version number replaced by one from 1 up to the current one.
constexpr bool is_task_id_of(std::string_view id, std::string_view task) {
  const std::string_view current = task_id(task);
  const std::size_t v = current.rfind("-v");
  if (current.empty() || id.size() <= v + 2 || id.substr(0, v + 2) != current.substr(0, v + 2))
    return false;
  int n = 0;
  for (char c : id.substr(v + 2)) {
    if (c < '0' || c > '9' || n > 1000) return false;
    n = 10 * n + (c - '0');
  }
  int now = 0;
  for (char c : current.substr(v + 2)) now = 10 * now + (c - '0');
  return id[v + 2] != '0' && n >= 1 && n <= now;
}

// The file's "task_id" when it has one ("" for files written before task ids): a version
// of `task`, or a FileError naming `source`.
inline std::string read_task_id(const Json& doc, std::string_view task, std::string_view source) {
  if (!doc.is_object() || !doc.contains("task_id")) return "";
  const Json& id = doc["task_id"];
  if (!id.is_string() || !is_task_id_of(id.get<std::string>(), task))
    json_error(source, "key 'task_id' must be a version of " + std::string(task) + ", at most \"" +
                           std::string(task_id(task)) + "\"");
  return id.get<std::string>();
}

}  // namespace testbed
