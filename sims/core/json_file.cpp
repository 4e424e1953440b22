#include "core/json_file.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/nesting.hpp"
#include "core/version.hpp"

namespace testbed {

void write_json_file(const std::filesystem::path& path, const Json& doc) {
  write_file_atomic(path, doc.dump(2) + "\n");
}

Json read_json_file(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  if (const long line = json_too_deep(text))
    throw FileError("'" + path.string() + "' line " + std::to_string(line) +
                    ": arrays and objects nest deeper than " + std::to_string(kMaxNesting));
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range for a number such as 1e999 that no double holds.
    throw FileError("'" + path.string() + "' is not valid JSON: " + e.what());
  }
}

namespace {
// The integer `v` holds, when it is one within [lo, hi]: nlohmann keeps integers above
// INT64_MAX unsigned, and get<int>/get<long> would wrap them (4294967297 read as 1).
bool integer_within(const Json& v, long lo, long hi, long& out) {
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    if (hi < 0 || u > static_cast<std::uint64_t>(hi) ||
        (lo > 0 && u < static_cast<std::uint64_t>(lo)))
      return false;
    out = static_cast<long>(u);
    return true;
  }
  if (!v.is_number_integer()) return false;
  const std::int64_t i = v.get<std::int64_t>();
  if (i < lo || i > hi) return false;
  out = static_cast<long>(i);
  return true;
}
}  // namespace

int check_format(const Json& doc, std::string_view format, int max_version,
                 std::string_view source) {
  const std::string where(source);
  if (!doc.is_object()) throw FileError(where + ": expected a JSON object at top level");
  const auto f = doc.find("format");
  if (f == doc.end() || !f->is_string() || f->get<std::string>() != format) {
    throw FileError(where + ": key 'format' must be \"" + std::string(format) + "\"");
  }
  const auto v = doc.find("version");
  long version = 0;
  if (v == doc.end() || !integer_within(*v, 1, max_version, version)) {
    throw FileError(where + ": key 'version' must be an integer from 1 to " +
                    std::to_string(max_version) + " (this build reads up to version " +
                    std::to_string(max_version) + ")");
  }
  return static_cast<int>(version);
}

void json_error(std::string_view source, const std::string& what) {
  throw FileError(std::string(source) + ": " + what);
}

const Json& json_field(const Json& obj, const char* key, std::string_view source,
                       const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) json_error(source, where + "missing key '" + key + "'");
  return *it;
}

double json_number(const Json& v, std::string_view source, const std::string& what, double lo,
                   double hi) {
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
      v.get<double>() > hi) {
    std::ostringstream range;
    range << lo << " to " << hi;
    json_error(source, what + " must be a finite number from " + range.str());
  }
  return v.get<double>();
}

long json_integer(const Json& v, std::string_view source, const std::string& what, long lo,
                  long hi) {
  long out = 0;
  if (!integer_within(v, lo, hi, out)) {
    json_error(source, what + " must be an integer from " + std::to_string(lo) + " to " +
                           std::to_string(hi));
  }
  return out;
}

bool json_boolean(const Json& v, std::string_view source, const std::string& what) {
  if (!v.is_boolean()) json_error(source, what + " must be true or false");
  return v.get<bool>();
}

double json_number_field(const Json& obj, const char* key, std::string_view source,
                         const std::string& where, double lo, double hi) {
  return json_number(json_field(obj, key, source, where), source, where + key, lo, hi);
}

long json_integer_field(const Json& obj, const char* key, std::string_view source,
                        const std::string& where, long lo, long hi) {
  return json_integer(json_field(obj, key, source, where), source, where + key, lo, hi);
}

bool json_boolean_field(const Json& obj, const char* key, std::string_view source,
                        const std::string& where) {
  return json_boolean(json_field(obj, key, source, where), source, where + key);
}

Json provenance() {
  return Json{{"testbed_version", std::string(version())},
              {"git_commit", std::string(git_commit())},
              {"build_type", std::string(build_type())}};
}

}  // namespace testbed
