#include "app/bench_kit.hpp"

#include <cstdio>
#include <fstream>

namespace testbed::cli {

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

void add_bench_flags(ArgParser& parser, int& repeats, bool& json) {
  parser.option("--repeats", "N",
                "timed chunks per configuration (default " + std::to_string(repeats) + ")",
                [&repeats](const std::string& v) {
                  repeats = static_cast<int>(parse_integer("--repeats", v, 1, 1000));
                });
  parser.flag("--json", "print JSON instead of a table", &json);
}

void print_bench_json(const std::string& benchmark, int repeats, Json figures) {
  figures["benchmark"] = benchmark;
  figures["cpu"] = cpu_model();
  figures["repeats"] = repeats;
  figures["provenance"] = provenance();
  std::printf("%s\n", figures.dump(2).c_str());
}

}  // namespace testbed::cli
