#pragma once
// A trajectory file's schema as data: the header fields a task adds (key, the member they
// fill, a number's bounds) and, for a frame table, its columns. One writer and one reader
// serve every task; a task's file lists its fields and checks what a bound cannot say.
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "trajectory/file.hpp"

namespace testbed::trajectory {

template <class T>
struct Field {
  const char* key;
  std::variant<double T::*, int T::*, bool T::*, std::string T::*> member;
  double lo = 0.0, hi = 0.0;  // a number's bounds, inclusive (an integer's too)
};

template <class Frame>
struct Column {
  const char* name;
  double Frame::*member;
};

template <class T>
using FrameOf = typename decltype(T::frames)::value_type;

// A task's frame-table file: its name, its own header fields, its frame's columns, and
// what a frame must satisfy beyond finite numbers and increasing times (the rule broken,
// or nullptr).
template <class T>
struct FrameTable {
  std::string_view task;
  std::span<const Field<T>> fields;
  std::span<const Column<FrameOf<T>>> columns;
  const char* (*frame_fault)(const T&, const FrameOf<T>&) = nullptr;
};

template <class T>
Json fields_json(const T& t, std::span<const Field<std::type_identity_t<T>>> fields) {
  Json out = Json::object();
  for (const Field<T>& f : fields)
    std::visit([&](auto member) { out[f.key] = t.*member; }, f.member);
  return out;
}

// Fills t's members from doc's keys, in the order listed; throws FileError naming
// `source` and the first key that is missing, of the wrong kind or out of bounds.
template <class T>
void read_fields(const Json& doc, std::string_view source,
                 std::span<const Field<std::type_identity_t<T>>> fields, T& t) {
  for (const Field<T>& f : fields) {
    std::visit(
        [&](auto member) {
          using V = std::remove_cvref_t<decltype(t.*member)>;
          if constexpr (std::is_same_v<V, double>) {
            t.*member = finite_field(doc, f.key, source, f.lo, f.hi);
          } else if constexpr (std::is_same_v<V, int>) {
            t.*member = static_cast<int>(json_integer(json_field(doc, f.key, source), source,
                                                      std::string("key '") + f.key + "'",
                                                      static_cast<long>(f.lo),
                                                      static_cast<long>(f.hi)));
          } else if constexpr (std::is_same_v<V, bool>) {
            t.*member = boolean_field(doc, f.key, source);
          } else {
            t.*member = string_field(doc, f.key, source);
          }
        },
        f.member);
  }
}

// The columns' names, as frame_table_file and read_frames take them.
template <class T>
std::vector<const char*> column_names(const FrameTable<T>& table) {
  std::vector<const char*> names;
  for (const auto& c : table.columns) names.push_back(c.name);
  return names;
}

template <class T>
Json frame_table_json(const T& t, const FrameTable<T>& table) {
  Json frames = Json::array();
  for (const FrameOf<T>& frame : t.frames) {
    Json row = Json::array();
    for (const auto& c : table.columns) row.push_back(frame.*c.member);
    frames.push_back(std::move(row));
  }
  return frame_table_file(table.task, fields_json(t, table.fields), t.decisions,
                          column_names(table), std::move(frames));
}

// The header, the task's fields, the decisions and the frames, each checked.
template <class T>
T read_frame_table(const Json& doc, std::string_view source, const FrameTable<T>& table) {
  check_file_header(doc, table.task, source);
  T t;
  read_fields(doc, source, table.fields, t);
  t.decisions = decisions_field(doc, source);
  for (const std::vector<double>& row :
       read_frames(doc, source, column_names(table), t.decisions)) {
    FrameOf<T> frame;
    for (std::size_t k = 0; k < row.size(); ++k) frame.*table.columns[k].member = row[k];
    if (const char* fault = table.frame_fault ? table.frame_fault(t, frame) : nullptr)
      json_error(source, "frame " + std::to_string(t.frames.size()) + ": " + fault);
    t.frames.push_back(frame);
  }
  return t;
}

}  // namespace testbed::trajectory
