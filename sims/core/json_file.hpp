#pragma once
// JSON output and input with the project's conventions: every result file is written
// atomically and carries a format name and version; readers check both and name the file
// in every error.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace testbed {

using Json = nlohmann::json;

// Writes `doc` pretty-printed (2-space indent, trailing newline), atomically.
void write_json_file(const std::filesystem::path& path, const Json& doc);

// Parses a file; a syntax error becomes a FileError naming the file and position.
Json read_json_file(const std::filesystem::path& path);

// Checks doc["format"] == format and 1 <= doc["version"] <= max_version; returns the
// version. `source` names the file in errors.
int check_format(const Json& doc, std::string_view format, int max_version,
                 std::string_view source);

// Validation helpers for readers of versioned files: every failure is a FileError that
// names `source` (the file), the key or item (`what`) and what is allowed.
[[noreturn]] void json_error(std::string_view source, const std::string& what);
// obj[key]; `where` prefixes the message (e.g. "frame 3: ").
const Json& json_field(const Json& obj, const char* key, std::string_view source,
                       const std::string& where = "");
// A finite number in [lo, hi].
double json_number(const Json& v, std::string_view source, const std::string& what, double lo,
                   double hi);
// An integer in [lo, hi].
long json_integer(const Json& v, std::string_view source, const std::string& what, long lo,
                  long hi);

// true or false.
bool json_boolean(const Json& v, std::string_view source, const std::string& what);

// obj[key] read as json_number / json_integer / json_boolean, the message naming
// `where` + key.
double json_number_field(const Json& obj, const char* key, std::string_view source,
                         const std::string& where, double lo, double hi);
long json_integer_field(const Json& obj, const char* key, std::string_view source,
                        const std::string& where, long lo, long hi);
bool json_boolean_field(const Json& obj, const char* key, std::string_view source,
                        const std::string& where);

// Provenance block for result files: version, git commit, build type. Holds nothing that
// varies between equivalent runs (no time, host, path or thread count).
Json provenance();

}  // namespace testbed
