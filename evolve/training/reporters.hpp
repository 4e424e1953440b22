#pragma once
// What a training run tells as it goes, kept apart from the loop (as neat-python's
// reporters are): each generation's record and the run's notes (champions, stops) go to
// every reporter. The progress reporter writes the status line on stdout; the log
// reporter appends generations.jsonl.
#include <string>
#include <string_view>

#include "core/json_file.hpp"
#include "evolve/training/progress.hpp"
#include "evolve/training/run_directory.hpp"

namespace testbed::run {

struct GenerationRecord {
  const Json& line;  // the generations.jsonl line
  int phase = 1, generation = 0, generations = 0;
  double best = 0.0, mean = 0.0, sim_hours = 0.0;
  std::string_view unit;                        // of best and mean (" s" or "")
  long done = 0, total = 0, done_at_start = 0;  // generations, for the ETA
  double elapsed_s = 0.0;
};

class Reporter {
 public:
  virtual ~Reporter() = default;
  virtual void generation(const GenerationRecord& r) = 0;
  virtual void note(const std::string& /*text*/) {}
};

class ProgressReporter final : public Reporter {
 public:
  explicit ProgressReporter(bool quiet) : progress_(stdout, quiet) {}
  void generation(const GenerationRecord& r) override;
  void note(const std::string& text) override { progress_.line(text); }

 private:
  Progress progress_;
};

class LogReporter final : public Reporter {
 public:
  explicit LogReporter(const RunDirectory& dir) : dir_(dir) {}
  void generation(const GenerationRecord& r) override { dir_.append_generation(r.line); }

 private:
  const RunDirectory& dir_;
};

}  // namespace testbed::run
