#pragma once
// Nesting limits checked on the text before a parser sees it: nlohmann::json and toml++
// recurse per level, so a policy file nested 200 000 deep or a TOML key of 30 000 dotted
// parts overflowed the stack (SIGSEGV) before any error could be reported.
#include <string>
#include <string_view>

namespace testbed {

inline constexpr int kMaxNesting = 256;

// The first line where JSON arrays/objects nest deeper than `limit` (outside strings), or 0.
long json_too_deep(std::string_view text, int limit = kMaxNesting);
// The first line where TOML nests deeper than `limit`: dotted key parts, [table.header]
// parts, or inline arrays/tables (outside strings and comments), or 0.
long toml_too_deep(std::string_view text, int limit = kMaxNesting);

}  // namespace testbed
