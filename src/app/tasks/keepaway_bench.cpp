// testbed bench keepaway: a keepaway cycle's cost against raw Box2D stepping.
#include <cstdio>

#include "app/bench_kit.hpp"
#include "app/tasks/keepaway.hpp"
#include "core/json_file.hpp"
#include "sims/keepaway/benchmark.hpp"

namespace testbed::cli {

int keepaway_bench(std::span<const std::string> args) {
  ArgParser parser("testbed bench keepaway",
                   "Measures the cost of a whole keepaway cycle (physics, perception, five\n"
                   "behaviours, the referee; 3v2, 20 x 20 m, v19, all noise on, hand-coded\n"
                   "keepers) against raw Box2D stepping of the same bodies, interleaved in the\n"
                   "same run, and prints simulated seconds per wall second per core; also the\n"
                   "same cycles under restricted vision (visible_angle 90) and their cost\n"
                   "against 360 degrees.");
  keepaway::KeepawayBenchOptions options;
  options.repeats = 15;  // the command's default since it was written (docs/results.md's runs)
  bool json = false;
  add_bench_flags(parser, options.repeats, json);
  if (!parser.parse(args)) return 0;
  const int repeats = options.repeats;
  const keepaway::KeepawayBenchReport r = keepaway::run_keepaway_benchmark(options);
  const double ratio_best = r.cycle_best_ns / r.raw_best_ns;
  const double ratio_median = r.cycle_median_ns / r.raw_median_ns;
  if (json) {
    print_bench_json("keepaway", repeats,
                     {{"cycles_per_chunk", options.cycles_per_chunk},
                      {"cycle_best_ns", r.cycle_best_ns},
                      {"cycle_median_ns", r.cycle_median_ns},
                      {"box2d_raw_best_ns", r.raw_best_ns},
                      {"box2d_raw_median_ns", r.raw_median_ns},
                      {"cycle_over_raw_best", ratio_best},
                      {"cycle_over_raw_median", ratio_median},
                      {"x_realtime_per_core", r.x_realtime_best},
                      {"restricted_cycle_best_ns", r.restricted_best_ns},
                      {"restricted_cycle_median_ns", r.restricted_median_ns},
                      {"restricted_over_full_best", r.restricted_over_full_best},
                      {"restricted_over_full_median", r.restricted_over_full_median}});
    return 0;
  }
  std::printf("keepaway benchmark on %s: 3v2, 20 x 20 m, v19, all noise on, hand-coded keepers\n",
              cpu_model().c_str());
  std::printf("%d chunks x %d cycles, interleaved with the Box2D-only baseline\n", repeats,
              options.cycles_per_chunk);
  std::printf("  whole cycle      best %8.0f ns  median %8.0f ns  -> %.0fx real time per core\n",
              r.cycle_best_ns, r.cycle_median_ns, r.x_realtime_best);
  std::printf("  Box2D substeps   best %8.0f ns  median %8.0f ns\n", r.raw_best_ns,
              r.raw_median_ns);
  std::printf("  cycle / raw Box2D: best %.2f, median %.2f (target <= 2)\n", ratio_best,
              ratio_median);
  std::printf("  restricted vision (visible_angle 90): best %8.0f ns  median %8.0f ns\n",
              r.restricted_best_ns, r.restricted_median_ns);
  std::printf("  restricted / 360 degrees: best %.3f, median of chunk pairs %.3f\n",
              r.restricted_over_full_best, r.restricted_over_full_median);
  return 0;
}

}  // namespace testbed::cli
