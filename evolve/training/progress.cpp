#include "evolve/training/progress.hpp"

#include <unistd.h>

namespace testbed::run {

Progress::Progress(std::FILE* out, bool quiet)
    : out_(out), tty_(isatty(fileno(out)) != 0), quiet_(quiet) {}

namespace {
std::string clock(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}
}  // namespace

void Progress::generation(const std::string& status, long done, long total, double elapsed_s,
                          long done_at_start) {
  if (quiet_) return;
  const long here = done - done_at_start;
  const std::string eta =
      here > 0 ? clock(elapsed_s / static_cast<double>(here) * static_cast<double>(total - done))
               : "?";
  if (tty_) {
    const int width = 24;
    const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(out_, "\r\033[K[%s] %s  ETA %s", bar.c_str(), status.c_str(), eta.c_str());
    status_shown_ = true;
  } else {
    std::fprintf(out_, "%s  (%ld/%ld, ETA %s)\n", status.c_str(), done, total, eta.c_str());
  }
  std::fflush(out_);
}

void Progress::line(const std::string& text) {
  if (quiet_) return;
  if (status_shown_) std::fputs("\r\033[K", out_);
  status_shown_ = false;
  std::fprintf(out_, "%s\n", text.c_str());
  std::fflush(out_);
}

}  // namespace testbed::run
