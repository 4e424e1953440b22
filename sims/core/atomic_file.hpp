#pragma once
// Output files are written to a temporary name in the same directory and renamed over
// the target, so a crash or an error leaves either the old file whole or the new one
// complete, never a partial file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace testbed {

// Throws FileError naming the path when the directory is missing or unwritable.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// Checks, before any work, that `path` can be written by write_file_atomic: its folder
// exists and it is not itself a folder. FileError names `flag` and the path.
void check_output_file(const std::filesystem::path& path, const std::string& flag);

// The whole of a regular file (FileError for anything else: a FIFO, a device, a folder),
// at most `max_bytes` (kMaxInputBytes by default: 256 MiB, far above any config, policy,
// checkpoint or trajectory this project writes).
inline constexpr std::uint64_t kMaxInputBytes = std::uint64_t{256} << 20;
std::string read_file(const std::filesystem::path& path, std::uint64_t max_bytes = kMaxInputBytes);

}  // namespace testbed
