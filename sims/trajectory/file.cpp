#include "trajectory/file.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed::trajectory {

Json file_header(std::string_view task) {
  return Json{{"format", kFormat},
              {"version", kVersion},
              {"task", std::string(task)},
              {"task_id", std::string(task_id(task))},
              {"provenance", provenance()}};
}

Json frame_table_file(std::string_view task, Json fields, int decisions,
                      std::span<const char* const> columns, Json frames) {
  Json doc = file_header(task);
  doc.update(fields);
  doc["decisions"] = decisions;
  doc["columns"] = Json(std::vector<std::string>(columns.begin(), columns.end()));
  doc["frames"] = std::move(frames);
  return doc;
}

void check_file_header(const Json& doc, std::string_view task, std::string_view source) {
  check_format(doc, kFormat, kVersion, source);
  if (json_field(doc, "task", source) != std::string(task))
    json_error(source, "key 'task' must be \"" + std::string(task) + "\" for a " +
                           std::string(task) + " trajectory");
  read_task_id(doc, task, source);
}

double finite_field(const Json& obj, const char* key, std::string_view source, double lo,
                    double hi) {
  return json_number(json_field(obj, key, source), source, std::string("key '") + key + "'", lo,
                     hi);
}

std::string string_field(const Json& obj, const char* key, std::string_view source) {
  const Json& v = json_field(obj, key, source);
  if (!v.is_string()) json_error(source, std::string("key '") + key + "' must be a string");
  return v.get<std::string>();
}

bool boolean_field(const Json& obj, const char* key, std::string_view source) {
  const Json& v = json_field(obj, key, source);
  if (!v.is_boolean()) json_error(source, std::string("key '") + key + "' must be true or false");
  return v.get<bool>();
}

int decisions_field(const Json& obj, std::string_view source) {
  const Json& d = json_field(obj, "decisions", source);
  if (!d.is_number_integer() || d.get<long long>() < 0 || d.get<long long>() > 100000000)
    json_error(source, "key 'decisions' must be a non-negative integer");
  return d.get<int>();
}

std::vector<std::vector<double>> read_frames(const Json& doc, std::string_view source,
                                             std::span<const char* const> columns, int decisions) {
  if (json_field(doc, "columns", source) !=
      Json(std::vector<std::string>(columns.begin(), columns.end()))) {
    std::string list;
    for (const char* c : columns) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
    json_error(source, "key 'columns' must be [" + list + "]");
  }
  const Json& frames = json_field(doc, "frames", source);
  if (!frames.is_array()) json_error(source, "key 'frames' must be an array");
  if (frames.size() != static_cast<std::size_t>(decisions) + 1) {
    json_error(source, "key 'frames' must hold decisions + 1 = " + std::to_string(decisions + 1) +
                           " frames (has " + std::to_string(frames.size()) + ")");
  }
  const std::size_t n = columns.size();
  std::vector<std::vector<double>> rows;
  rows.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Json& f = frames[i];
    const std::string where = "frame " + std::to_string(i);
    if (!f.is_array() || f.size() != n)
      json_error(source, where + " must be an array of " + std::to_string(n) + " numbers");
    std::vector<double> row(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (!f[k].is_number() || !std::isfinite(f[k].get<double>()))
        json_error(source, where + ": '" + columns[k] + "' must be a finite number");
      row[k] = f[k].get<double>();
    }
    if (i > 0 && !(row[0] > rows.back()[0])) json_error(source, where + ": times must increase");
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace testbed::trajectory
