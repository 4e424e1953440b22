#include "evolve/training/reporters.hpp"

#include <cstdio>

namespace testbed::run {

void ProgressReporter::generation(const GenerationRecord& r) {
  const std::string unit(r.unit);
  char buf[200];
  std::snprintf(buf, sizeof buf, "phase %d gen %d/%d: best %.2f%s, mean %.2f%s, %.1f sim h",
                r.phase, r.generation, r.generations, r.best, unit.c_str(), r.mean, unit.c_str(),
                r.sim_hours);
  progress_.generation(buf, r.done, r.total, r.elapsed_s, r.done_at_start);
}

}  // namespace testbed::run
