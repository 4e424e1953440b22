#pragma once
// What every `testbed bench` benchmark shares: the CPU it ran on (for the report's
// header and JSON) and the common flags.
#include <string>

#include "app/args.hpp"
#include "core/json_file.hpp"

namespace testbed::cli {

// The "model name" line of /proc/cpuinfo, or "unknown".
std::string cpu_model();

// --repeats N (timed chunks, 1 to 1000) and --json.
void add_bench_flags(ArgParser& parser, int& repeats, bool& json);

// Prints a benchmark's --json: `figures` with "benchmark" (its name), "cpu", "repeats"
// and "provenance" (the build and host) added.
void print_bench_json(const std::string& benchmark, int repeats, Json figures);

}  // namespace testbed::cli
