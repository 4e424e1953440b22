#pragma once
// Build provenance, filled in at build time by cmake/write_version_info.cmake.
#include <string_view>

namespace testbed {
std::string_view version();
std::string_view git_commit();  // full hash, "-dirty" when tracked files differ from HEAD
std::string_view build_type();
}  // namespace testbed
