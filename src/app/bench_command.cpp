// testbed bench acrobot|keepaway|train|render: costs as ratios against baselines measured
// in the same run.
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/render_bench.hpp"
#include "app/train_bench.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "sims/acrobot/benchmark.hpp"
#include "sims/keepaway/benchmark.hpp"

namespace testbed::cli {

namespace {
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}
int keepaway_bench(int repeats, bool json) {
  keepaway::KeepawayBenchOptions options;
  options.repeats = repeats;
  const keepaway::KeepawayBenchReport r = keepaway::run_keepaway_benchmark(options);
  const double ratio_best = r.cycle_best_ns / r.raw_best_ns;
  const double ratio_median = r.cycle_median_ns / r.raw_median_ns;
  if (json) {
    std::printf("%s\n", Json{{"benchmark", "keepaway"},
                             {"cpu", cpu_model()},
                             {"repeats", repeats},
                             {"cycles_per_chunk", options.cycles_per_chunk},
                             {"cycle_best_ns", r.cycle_best_ns},
                             {"cycle_median_ns", r.cycle_median_ns},
                             {"box2d_raw_best_ns", r.raw_best_ns},
                             {"box2d_raw_median_ns", r.raw_median_ns},
                             {"cycle_over_raw_best", ratio_best},
                             {"cycle_over_raw_median", ratio_median},
                             {"x_realtime_per_core", r.x_realtime_best},
                             {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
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
  return 0;
}

}  // namespace

int bench_command(std::span<const std::string> args) {
  ArgParser parser("testbed bench",
                   "Measures costs and prints them as ratios against baselines measured in the\n"
                   "same run (the machines are shared; absolute times are noisy).\n"
                   "Benchmarks: acrobot (ns per decision, rk4 and ode, both cases, against raw\n"
                   "dWorldStep on the same model); keepaway (simulated seconds per wall second\n"
                   "per core, against raw Box2D stepping of the same bodies); train (keepaway\n"
                   "SBB training decisions per second against hand-coded keepaway eval); render\n"
                   "(drawing, read-back, PNG and MP4 encoding against an empty clear and a bare\n"
                   "ffmpeg pipe).");
  std::string which;
  parser.positional("BENCHMARK", "acrobot | keepaway | train | render", &which, true);
  acrobot::BenchOptions options;
  parser.option("--repeats", "N", "timed chunks per configuration (default 15)",
                [&](const std::string& v) {
                  options.repeats = static_cast<int>(parse_integer("--repeats", v, 1, 1000));
                });
  parser.option("--decisions", "N", "decisions per chunk (default 2000)",
                [&](const std::string& v) {
                  options.decisions_per_chunk =
                      static_cast<int>(parse_integer("--decisions", v, 10, 10000000));
                });
  bool json = false;
  parser.flag("--json", "print JSON instead of a table", &json);
  if (!parser.parse(args)) return 0;
  if (which == "keepaway") return keepaway_bench(options.repeats, json);
  if (which == "train") return train_bench(std::min(options.repeats, 5), json);
  if (which == "render") return render_bench(std::min(options.repeats, 5), json);
  if (which != "acrobot") {
    throw UsageError("testbed bench: unknown benchmark '" + which +
                     "' (allowed: acrobot, keepaway, train, render)");
  }

  const acrobot::BenchReport report = acrobot::run_benchmark(options);
  const std::string cpu = cpu_model();
  const unsigned cores = std::thread::hardware_concurrency();
  if (json) {
    Json rows = Json::array(), ratios = Json::array();
    for (const auto& r : report.rows) {
      rows.push_back({{"name", r.name},
                      {"world_steps_per_decision", r.world_steps},
                      {"best_ns_per_decision", r.best_ns},
                      {"median_ns_per_decision", r.median_ns}});
    }
    for (const auto& r : report.ratios) {
      ratios.push_back({{"name", r.name},
                        {"best", r.best},
                        {"median", r.median},
                        {"target", r.target},
                        {"meets_target", r.meets_target}});
    }
    std::printf("%s\n", Json{{"benchmark", "acrobot"},
                             {"cpu", cpu},
                             {"cores", cores},
                             {"repeats", options.repeats},
                             {"decisions_per_chunk", options.decisions_per_chunk},
                             {"rows", rows},
                             {"ratios", ratios},
                             {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
    return 0;
  }
  std::printf("acrobot benchmark on %s (%u cores), %d chunks x %d decisions per configuration\n",
              cpu.c_str(), cores, options.repeats, options.decisions_per_chunk);
  std::printf("%-16s %12s %16s %16s %14s\n", "configuration", "ODE steps", "best ns/dec",
              "median ns/dec", "ns/ODE step");
  for (const auto& r : report.rows) {
    std::printf("%-16s %12d %16.0f %16.0f", r.name.c_str(), r.world_steps, r.best_ns, r.median_ns);
    if (r.world_steps > 0) std::printf(" %14.0f", r.best_ns / r.world_steps);
    std::printf("\n");
  }
  std::printf("\n%-28s %10s %10s %12s %s\n", "ratio", "best", "median", "target", "");
  for (const auto& r : report.ratios) {
    std::printf("%-28s %10.3f %10.3f %12s %s\n", r.name.c_str(), r.best, r.median, r.target.c_str(),
                r.target == "(no target)" ? "" : (r.meets_target ? "met" : "NOT MET"));
  }
  return 0;
}

}  // namespace testbed::cli
