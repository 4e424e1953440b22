#pragma once
// What the acrobot's and the double pole's trajectory files share: a frame table (a
// "columns" header and one array of numbers per decision instant) and checked fields.
// Every reader throws FileError naming `source` and the offending key or frame.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"

namespace testbed::trajectory {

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

}  // namespace testbed::trajectory
