#include "trajectory/task_ids.hpp"

#include <utility>
#include <vector>

namespace testbed {

namespace {
std::vector<std::pair<std::string_view, std::string_view>>& task_ids() {
#define TESTBED_TASK_ID_PAIR(name, Name, id) {#name, id},
  static std::vector<std::pair<std::string_view, std::string_view>> ids{
      TESTBED_TASKS(TESTBED_TASK_ID_PAIR)};
#undef TESTBED_TASK_ID_PAIR
  return ids;
}

// The number after "-v" at `at` of `s`, or -1 when it is not one (or has a leading zero).
int version_at(std::string_view s, std::size_t at) {
  if (at >= s.size() || s[at] == '0') return -1;
  int n = 0;
  for (char c : s.substr(at)) {
    if (c < '0' || c > '9' || n > 1000) return -1;
    n = 10 * n + (c - '0');
  }
  return n;
}
}  // namespace

std::string_view task_id(std::string_view task) {
  for (const auto& [name, id] : task_ids())
    if (name == task) return id;
  return "";
}

void add_task_id(std::string_view task, std::string_view id) {
  task_ids().emplace_back(task, id);
}

bool is_task_id_of(std::string_view id, std::string_view task) {
  const std::string_view current = task_id(task);
  const std::size_t v = current.rfind("-v");
  if (current.empty() || id.size() <= v + 2 || id.substr(0, v + 2) != current.substr(0, v + 2))
    return false;
  const int n = version_at(id, v + 2);
  return n >= 1 && n <= version_at(current, v + 2);
}

}  // namespace testbed
