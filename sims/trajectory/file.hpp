#pragma once
// What the tasks' trajectory files share: the header (format "testbed-trajectory",
// version, task, task id, provenance), checked fields and, for the acrobot and the double
// pole, a frame table (a "columns" header and one array of numbers per decision instant).
// Every reader throws FileError naming `source` and the offending key or frame.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"

namespace testbed::trajectory {

inline constexpr std::string_view kFormat = "testbed-trajectory";
inline constexpr int kVersion = 1;

// The header every trajectory file opens with (the task id is the task's current one,
// task_ids.hpp); the task's own fields are added to it.
Json file_header(std::string_view task);
// A file with a frame table: the header, the task's own `fields`, the episode's
// `decisions`, and the `frames` (one array of numbers each) under their `columns`.
Json frame_table_file(std::string_view task, Json fields, int decisions,
                      std::span<const char* const> columns, Json frames);
// Checks the header: the format and version, doc["task"] == `task` and its task id.
void check_file_header(const Json& doc, std::string_view task, std::string_view source);

// obj[key], a finite number in [lo, hi].
double finite_field(const Json& obj, const char* key, std::string_view source, double lo,
                    double hi);
// obj[key], a string.
std::string string_field(const Json& obj, const char* key, std::string_view source);
// obj[key], true or false.
bool boolean_field(const Json& obj, const char* key, std::string_view source);
// obj["decisions"], an integer in [0, 10^8].
int decisions_field(const Json& obj, std::string_view source);

// doc["columns"] must be `columns`, and doc["frames"] decisions + 1 arrays of that many
// finite numbers whose first (the time, s) increases from frame to frame.
std::vector<std::vector<double>> read_frames(const Json& doc, std::string_view source,
                                             std::span<const char* const> columns, int decisions);

// Writes to_json(t), the task's writer (found by argument-dependent lookup), atomically.
template <class T>
void save(const std::filesystem::path& path, const T& t) {
  write_json_file(path, to_json(t));
}

// The file at `path` read by a task's reader (such as acrobot_trajectory_from_json).
template <class Read>
auto load(const std::filesystem::path& path, Read read) {
  return read(read_json_file(path), path.string());
}

}  // namespace testbed::trajectory
