#pragma once
// A content hash for provenance (config hashes): 64-bit FNV-1a, printed as 16 hex
// digits. Not cryptographic; it tells configs apart and ties checkpoints to theirs.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace testbed {

inline std::string content_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace testbed
