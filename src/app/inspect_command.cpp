// testbed inspect POLICY.json [--dot]: what a policy file holds, and its structure as a
// Graphviz graph (an SBB host hierarchy, or a NEAT genome); or what an rcssserver log of
// the keepaway cross-validation's reference holds.
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "core/error.hpp"
#include "evolve/play/policy_file.hpp"
#include "sims/keepaway/rcss_log.hpp"

namespace testbed::cli {

namespace {

void print_summary(const PolicyFile& f, const std::string& path) {
  std::printf("%s: %s policy for %s, %d inputs, %d actions\n", path.c_str(), f.algorithm.c_str(),
              f.task.c_str(), f.observation_size, f.num_actions);
  std::printf("  task id: %s\n",
              f.task_id.empty() ? "none (written before task ids)" : f.task_id.c_str());
  std::fputs(f.policy->describe().c_str(), stdout);
  if (f.training.is_object())
    for (const char* key : {"seed", "phase", "generation", "config_hash"})
      if (f.training.contains(key))
        std::printf("  training %s: %s\n", key, f.training[key].dump().c_str());
}

// The log kind by its name (.rcg, .rcl or .kwy, each maybe .xz), or empty.
std::string rcss_log_kind(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  if (name.ends_with(".xz")) name.resize(name.size() - 3);
  for (const char* kind : {".rcg", ".rcl", ".kwy"})
    if (name.ends_with(kind)) return kind + 1;
  return "";
}

void print_rcss_log(const std::string& path, const std::string& kind, int keepers, int takers) {
  namespace rcss = keepaway::rcss;
  if (kind == "rcg") {
    const rcss::GameLog g = rcss::read_rcg(path, keepers, takers);
    std::printf("%s: rcssserver game log, %zu shows", path.c_str(), g.shows.size());
    if (!g.shows.empty())
      std::printf(" (cycles %ld to %ld)", g.shows.front().time, g.shows.back().time);
    std::printf(", %d keepers and %d takers read\n", keepers, takers);
  } else if (kind == "rcl") {
    const rcss::CommandLog c = rcss::read_rcl(path, keepers, takers);
    std::printf("%s: rcssserver command log, body commands in %zu cycles\n", path.c_str(),
                c.by_time.size());
  } else {
    const rcss::EpisodeLog e = rcss::read_kwy(path);
    long cycles = 0;
    for (const rcss::EpisodeRecord& r : e.episodes) cycles += r.duration;
    std::printf("%s: keepaway episode log, %dv%d on %gx%g m, %zu episodes of %.2f s on average\n",
                path.c_str(), e.keepers, e.takers, e.length, e.width, e.episodes.size(),
                e.episodes.empty() ? 0.0 : 0.1 * cycles / static_cast<double>(e.episodes.size()));
  }
}

}  // namespace

int inspect_command(std::span<const std::string> args) {
  ArgParser parser("testbed inspect",
                   "Prints what a policy file holds: algorithm, task, sizes, structure and\n"
                   "training provenance; --dot writes a Graphviz graph instead (SBB hosts and\n"
                   "symbionts by level, or the NEAT genome), e.g. | dot -Tpng > policy.png.\n"
                   "Given an rcssserver log (.rcg, .rcl, .kwy, plain or .xz), checks it as\n"
                   "crossval keepaway reads it and says what it holds.");
  std::string path;
  parser.positional("FILE", "policy file (JSON, format testbed-policy), or an rcssserver log",
                    &path, true);
  bool dot = false;
  parser.flag("--dot", "write a Graphviz DOT graph to standard output", &dot);
  int keepers = 3, takers = 2;
  parser.option("--keepers", "K", "rcssserver logs: keepers in the log (default 3)",
                [&](const std::string& v) {
                  keepers = static_cast<int>(parse_integer("--keepers", v, 2, 11));
                });
  parser.option("--takers", "T", "rcssserver logs: takers in the log (default 2)",
                [&](const std::string& v) {
                  takers = static_cast<int>(parse_integer("--takers", v, 1, 11));
                });
  if (!parser.parse(args)) return 0;
  if (const std::string kind = rcss_log_kind(path); !kind.empty()) {
    if (dot) throw UsageError("testbed inspect --dot: " + path + " is not a policy file");
    print_rcss_log(path, kind, keepers, takers);
    return 0;
  }
  const PolicyFile f = read_policy_file(path);
  if (!dot) {
    print_summary(f, path);
    return 0;
  }
  const std::string graph = f.policy->dot();
  if (graph.empty())
    throw UsageError("testbed inspect --dot: " + std::string(f.policy->kind()) +
                     " has no graph to draw (" + path + ")");
  std::fputs(graph.c_str(), stdout);
  return 0;
}

}  // namespace testbed::cli
