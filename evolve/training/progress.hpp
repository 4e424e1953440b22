#pragma once
// Training progress on stdout: on a terminal one status line redrawn in place (phase,
// generation, best score, ETA); otherwise one plain line per generation, for logs.
#include <cstdio>
#include <string>

namespace testbed::run {

class Progress {
 public:
  explicit Progress(std::FILE* out, bool quiet = false);
  // `done` and `total` generations over the whole run; `elapsed_s` wall time so far in
  // this invocation, for the ETA.
  void generation(const std::string& status, long done, long total, double elapsed_s,
                  long done_at_start);
  // A line of its own (clears a status line first).
  void line(const std::string& text);

 private:
  std::FILE* out_;
  bool tty_;
  bool quiet_;
  bool status_shown_ = false;
};

}  // namespace testbed::run
