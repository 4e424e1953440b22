// testbed bench acrobot: the cost per decision of both engines in both cases, against
// raw dWorldStep on the same model.
#include <cstdio>
#include <thread>

#include "app/bench_kit.hpp"
#include "app/tasks/acrobot.hpp"
#include "core/json_file.hpp"
#include "sims/acrobot/benchmark.hpp"

namespace testbed::cli {

int acrobot_bench(std::span<const std::string> args) {
  ArgParser parser("testbed bench acrobot",
                   "Measures the cost per decision of the RK4 and ODE engines in both update\n"
                   "cases and of raw dWorldStep on the same model, the configurations\n"
                   "interleaved round-robin so load falls on all alike.");
  acrobot::BenchOptions options;
  bool json = false;
  add_bench_flags(parser, options.repeats, json);
  parser.option("--decisions", "N",
                "decisions per chunk (default " + std::to_string(options.decisions_per_chunk) + ")",
                [&](const std::string& v) {
                  options.decisions_per_chunk =
                      static_cast<int>(parse_integer("--decisions", v, 10, 10000000));
                });
  if (!parser.parse(args)) return 0;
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
    print_bench_json("acrobot", options.repeats,
                     {{"cores", cores},
                      {"decisions_per_chunk", options.decisions_per_chunk},
                      {"rows", rows},
                      {"ratios", ratios}});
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
