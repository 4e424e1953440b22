#pragma once
// A registry of entries that name themselves: the built-in ones, expanded from a
// compile-time list (trajectory/task_list.hpp, evolve/play/learner_list.hpp), then any a
// part of the program adds while it starts, before the first lookup (a task that
// registers itself, such as the tests' toy task). Lookups compare the entries' `Key`
// member.
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace testbed {

template <class Entry, auto Key = &Entry::name>
class Registry {
 public:
  Registry(std::initializer_list<const Entry*> built_in) : entries_(built_in) {}

  // Appends `entry`, which must outlive the registry; a name taken is a programming error.
  void add(const Entry& entry) {
    if (find(entry.*Key))
      throw std::logic_error("registry: '" + std::string(entry.*Key) + "' is registered twice");
    entries_.push_back(&entry);
  }

  const std::vector<const Entry*>& all() const { return entries_; }

  // The entry called `name`, or nullptr.
  const Entry* find(std::string_view name) const {
    for (const Entry* e : entries_)
      if (e->*Key == name) return e;
    return nullptr;
  }

  std::vector<std::string_view> names() const {
    std::vector<std::string_view> out;
    for (const Entry* e : entries_) out.push_back(e->*Key);
    return out;
  }

 private:
  std::vector<const Entry*> entries_;
};

}  // namespace testbed

// Defines `Type& function()`, a Registry whose built-in entries are what `ADDRESS(name,
// Name, id)` gives (`&kNameSuffix,`) for each line of the X-macro list `LIST`, in order.
#define TESTBED_LIST_REGISTRY(Type, function, LIST, ADDRESS) \
  Type& function() {                                        \
    static Type registry{LIST(ADDRESS)};                    \
    return registry;                                        \
  }
