#pragma once
// `testbed bench acrobot`: cost per decision of both engines in both cases, and the raw
// dWorldStep cost of the same two-body model, measured in one run with the
// configurations interleaved, so the figures that matter are ratios.
#include <string>
#include <vector>

namespace testbed::acrobot {

struct BenchOptions {
  int repeats = 15;               // chunks per configuration; best and median reported
  int decisions_per_chunk = 2000;
  int reset_every = 1024;         // decisions between resets to the start state
};

struct BenchRow {
  std::string name;       // "rk4.case1", "ode.case1", "ode_raw.case1", ...
  int world_steps = 0;    // ODE world steps per decision (0 for RK4)
  double best_ns = 0.0;   // per decision, fastest chunk
  double median_ns = 0.0; // per decision, median chunk
};

struct BenchRatio {
  std::string name;
  double best = 0.0;
  double median = 0.0;
  std::string target;  // e.g. "<= 1.25"
  bool meets_target = false;  // judged on the best-chunk ratio
};

struct BenchReport {
  std::vector<BenchRow> rows;
  std::vector<BenchRatio> ratios;
};

BenchReport run_benchmark(const BenchOptions& options);

}  // namespace testbed::acrobot
