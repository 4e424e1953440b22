#include "core/nesting.hpp"

namespace testbed {

long json_too_deep(std::string_view text, int limit) {
  int depth = 0;
  long line = 1;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > limit) return line;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return 0;
}

long toml_too_deep(std::string_view text, int limit) {
  int depth = 0;  // inline [ { nesting, across lines (multi-line arrays)
  long line = 1;
  int dots = 0;  // dotted parts of the current line's key or [header]
  char quote = 0;
  bool comment = false, before_value = true;
  for (char c : text) {
    if (c == '\n') {
      ++line;
      comment = false;
      dots = 0;
      before_value = depth == 0;
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (c == quote) quote = 0;  // escapes inside basic strings are rare in keys; ignored
      continue;
    }
    if (c == '"' || c == '\'')
      quote = c;
    else if (c == '#')
      comment = true;
    else if (c == '=')
      before_value = false;
    else if (c == '.' && before_value) {
      if (++dots > limit) return line;
    } else if ((c == '[' || c == '{') && !before_value) {
      if (++depth > limit) return line;
    } else if ((c == ']' || c == '}') && !before_value) {
      --depth;
    }
  }
  return 0;
}

}  // namespace testbed
