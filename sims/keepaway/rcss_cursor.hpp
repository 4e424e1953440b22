#pragma once
// Reading rcssserver's text logs a line at a time (rcss_log.cpp, see_log.cpp): a cursor
// over one line's numbers and tokens that fails with the file and line, and a loop over
// a text's lines. Internal to the log readers.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/error.hpp"

namespace testbed::keepaway::rcss {

[[noreturn]] inline void fail(const std::filesystem::path& path, long line, const std::string& what) {
  throw FileError(path.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                  what);
}

// Cursor over one line: numbers and fixed tokens, failing with the file and line.
class Cursor {
 public:
  Cursor(const char* p, const char* end, const std::filesystem::path& path, long line)
      : p_(p), end_(end), path_(path), line_(line) {}

  void skip_spaces() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t')) ++p_;
  }
  bool at(const char* token) const {
    const std::size_t n = std::strlen(token);
    return static_cast<std::size_t>(end_ - p_) >= n && std::memcmp(p_, token, n) == 0;
  }
  void expect(const char* token) {
    skip_spaces();
    if (!at(token)) fail(path_, line_, std::string("expected '") + token + "'");
    p_ += std::strlen(token);
  }
  double number() {
    skip_spaces();
    char* stop = nullptr;
    errno = 0;
    const double v = std::strtod(p_, &stop);
    if (stop == p_ || stop > end_ || errno == ERANGE || !std::isfinite(v))
      fail(path_, line_, "expected a finite number");
    p_ = stop;
    return v;
  }
  // A logged position, velocity or angle: a number, and how finely it was printed (the
  // digits after the point; an exponent counts as full precision).
  double quantity() {
    skip_spaces();
    const char* start = p_;
    const double v = number();
    const char* dot =
        static_cast<const char*>(std::memchr(start, '.', static_cast<std::size_t>(p_ - start)));
    int digits = dot == nullptr ? 0 : static_cast<int>(p_ - dot - 1);
    if (std::memchr(start, 'e', static_cast<std::size_t>(p_ - start)) != nullptr) digits = 17;
    max_digits_ = std::max(max_digits_, digits);
    return v;
  }
  int max_quantity_digits() const { return max_digits_; }
  long integer(int base = 10) {
    skip_spaces();
    char* stop = nullptr;
    errno = 0;
    const long v = std::strtol(p_, &stop, base);
    if (stop == p_ || stop > end_ || errno == ERANGE) fail(path_, line_, "expected an integer");
    p_ = stop;
    return v;
  }
  // Moves to just after the next occurrence of `token`; false (unmoved) if none.
  bool seek(const char* token) {
    const std::size_t n = std::strlen(token);
    for (const char* q = p_; q + n <= end_; ++q) {
      if (std::memcmp(q, token, n) == 0) {
        p_ = q + n;
        return true;
      }
    }
    return false;
  }
  const char* pos() const { return p_; }
  // The next `ch` on the line from here, or nullptr.
  const char* find(char ch) const {
    return static_cast<const char*>(std::memchr(p_, ch, static_cast<std::size_t>(end_ - p_)));
  }
  void set(const char* p) { p_ = p; }
  bool done() const { return p_ >= end_; }

 private:
  const char* p_;
  const char* end_;
  const std::filesystem::path& path_;
  long line_;
  int max_digits_ = 0;
};

// Calls f(line_number, begin, end) for every line of `text`.
template <class F>
void for_each_line(const std::string& text, F&& f) {
  long number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t stop = text.find('\n', start);
    if (stop == std::string::npos) stop = text.size();
    ++number;
    std::size_t e = stop;
    if (e > start && text[e - 1] == '\r') --e;
    f(number, text.data() + start, text.data() + e);
    start = stop + 1;
  }
}

}  // namespace testbed::keepaway::rcss
