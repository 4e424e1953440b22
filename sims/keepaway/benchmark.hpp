#pragma once
// `testbed bench keepaway`: simulated seconds per wall second of whole keepaway cycles
// (physics, perception, behaviours, referee) with the hand-coded keepers, and, in the same
// run, the raw cost of stepping the same Box2D bodies with the same substeps, and the cost
// of the same cycles under restricted vision (the server's 90-degree cone: necks, ghosts
// removed, the framework's say and hear for all five players).
#include <string>
#include <vector>

namespace testbed::keepaway {

struct KeepawayBenchOptions {
  int repeats = 9;        // timed chunks per configuration, interleaved
  int cycles_per_chunk = 20000;
};

struct KeepawayBenchReport {
  double cycle_best_ns = 0, cycle_median_ns = 0;  // whole cycle, hand-coded, defaults
  double raw_best_ns = 0, raw_median_ns = 0;      // Box2D substeps alone, same bodies
  double x_realtime_best = 0;                     // simulated / wall seconds, one core
  double restricted_best_ns = 0, restricted_median_ns = 0;  // whole cycle, visible_angle 90
  // Restricted over 360-degree cycle cost: of the best chunks, and the median of the
  // chunk-by-chunk ratios (each pair measured back to back).
  double restricted_over_full_best = 0, restricted_over_full_median = 0;
};

KeepawayBenchReport run_keepaway_benchmark(const KeepawayBenchOptions& options);

}  // namespace testbed::keepaway
