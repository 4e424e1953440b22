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

// The current id of a task by its name (a task of the list or one added); empty for
// another name.
std::string_view task_id(std::string_view task);

// Adds the id of a task outside the list (sims' add_task calls it), while the program
// starts.
void add_task_id(std::string_view task, std::string_view id);

// Whether `id` names a version of `task`, this build's or an older one: the current id
// with its version number replaced by one from 1 up to the current one.
bool is_task_id_of(std::string_view id, std::string_view task);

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
