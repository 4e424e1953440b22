#pragma once
// Output files are written to a temporary name in the same directory and renamed over
// the target, so a crash or an error leaves either the old file whole or the new one
// complete, never a partial file.
#include <filesystem>
#include <string_view>

namespace testbed {

// Throws FileError naming the path when the directory is missing or unwritable.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// Reads a whole file; throws FileError naming the path.
std::string read_file(const std::filesystem::path& path);

}  // namespace testbed
