#pragma once
// printf-style formatting into a std::string, for text built from many formatted pieces
// (inspect's summaries, Graphviz graphs). Lines longer than 255 characters are cut.
#include <cstdio>
#include <string>

namespace testbed {

template <class... Args>
std::string formatted(const char* format, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

}  // namespace testbed
