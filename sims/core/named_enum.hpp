#pragma once
// An enum whose values have names (a task's baselines, ...): lookup both ways, and parsing
// whose error names what was asked for and every allowed name.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "core/names.hpp"

namespace testbed {

template <class E, std::size_t N>
class NamedEnum {
 public:
  // `names` in the enum's order: names[i] is the enumerator of value i.
  constexpr explicit NamedEnum(std::array<std::string_view, N> names) : names_(names) {}

  constexpr std::span<const std::string_view> names() const { return names_; }
  std::string_view name(E e) const { return names_[static_cast<std::size_t>(e)]; }
  std::optional<E> find(std::string_view name) const {
    const std::optional<std::size_t> i = index_of(names_, name);
    if (!i) return std::nullopt;
    return static_cast<E>(*i);
  }
  // Throws UsageError "<what>: unknown <kind> '<name>' (allowed: a, b, c)".
  E parse(std::string_view name, std::string_view what, std::string_view kind) const {
    if (const std::optional<E> e = find(name)) return *e;
    throw UsageError(std::string(what) + ": unknown " + std::string(kind) + " '" +
                     std::string(name) + "' (allowed: " + joined(names_, ", ") + ")");
  }

 private:
  std::array<std::string_view, N> names_;
};

}  // namespace testbed
