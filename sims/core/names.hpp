#pragma once
// Lists of names (tasks, baselines, choices of a key): lookup, and the text that offers them
// in help and error messages.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace testbed {

// Where `name` is in `names`, if it is there.
inline std::optional<std::size_t> index_of(std::span<const std::string_view> names,
                                           std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  return std::nullopt;
}

// "a, b, c" for separator ", "; "a|b|c" for "|" (any range of strings or string views).
template <class Names>
std::string joined(const Names& names, std::string_view separator = ", ") {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += separator;
    out += n;
  }
  return out;
}

}  // namespace testbed
