// testbed inspect POLICY.json [--dot]: what a policy file holds, and its structure as a
// Graphviz graph (an SBB host hierarchy, or a NEAT genome); or what an rcssserver log of
// the keepaway cross-validation's reference holds.
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "core/error.hpp"
#include "evolve/policy_file.hpp"
#include "sims/keepaway/rcss_log.hpp"

namespace testbed::cli {

namespace {

void print_summary(const PolicyFile& f, const std::string& path) {
  std::printf("%s: %s policy for %s, %d inputs, %d actions\n", path.c_str(), f.algorithm.c_str(),
              f.task.c_str(), f.observation_size, f.num_actions);
  std::printf("  task id: %s\n",
              f.task_id.empty() ? "none (written before task ids)" : f.task_id.c_str());
  if (f.sbb) {
    const auto& levels = f.sbb->levels();
    std::printf("  root host %llu at level %d\n", static_cast<unsigned long long>(f.sbb->root()),
                f.sbb->level());
    for (const sbb::Population& p : levels) {
      long instructions = 0, effective = 0;
      for (const auto& [id, s] : p.symbionts) {
        instructions += static_cast<long>(s.program.code().size());
        effective += s.program.effective_size();
      }
      std::printf("  level %d: %zu host%s, %zu symbionts, %ld instructions (%ld effective)\n",
                  p.level, p.hosts.size(), p.hosts.size() == 1 ? "" : "s", p.symbionts.size(),
                  instructions, effective);
    }
  } else if (f.sarsa) {
    long nonzero = 0;
    for (const auto& w : f.sarsa->values.weights)
      for (double x : w) nonzero += x != 0.0;
    std::printf(
        "  linear Sarsa value function: %zu weight set%s of 2^%d, %ld nonzero; %d tilings per "
        "variable\n",
        f.sarsa->values.weights.size(), f.sarsa->values.weights.size() == 1 ? "" : "s",
        f.sarsa->params.memory_bits, nonzero, f.sarsa->params.tilings);
  } else {
    long enabled = 0, recurrent = 0, hidden = 0;
    for (const auto& l : f.neat->links) {
      enabled += l.enabled;
      recurrent += l.enabled && l.recurrent;
    }
    for (const auto& n : f.neat->nodes) hidden += n.kind == neat::NodeKind::hidden;
    std::printf("  genome %llu: %zu nodes (%ld hidden), %zu links (%ld enabled, %ld recurrent)\n",
                static_cast<unsigned long long>(f.neat->id), f.neat->nodes.size(), hidden,
                f.neat->links.size(), enabled, recurrent);
  }
  if (f.training.is_object())
    for (const char* key : {"seed", "phase", "generation", "config_hash"})
      if (f.training.contains(key))
        std::printf("  training %s: %s\n", key, f.training[key].dump().c_str());
}

// Hosts are boxes, symbionts ellipses labelled with their action and program size; an
// edge from a level-1 symbiont leads to the library host it names.
void print_sbb_dot(const sbb::PolicyModel& m) {
  std::printf("digraph policy {\n  rankdir=LR;\n");
  const auto& levels = m.levels();
  for (const sbb::Population& p : levels) {
    for (const sbb::Host& h : p.hosts) {
      std::printf("  h%llu [shape=box, label=\"host %llu\\nlevel %d\"];\n",
                  static_cast<unsigned long long>(h.id), static_cast<unsigned long long>(h.id),
                  p.level);
      for (sbb::Id s : h.members)
        std::printf("  h%llu -> s%llu;\n", static_cast<unsigned long long>(h.id),
                    static_cast<unsigned long long>(s));
    }
    for (const auto& [id, s] : p.symbionts) {
      if (p.level == 0)
        std::printf("  s%llu [label=\"symbiont %llu\\naction %d\\n%d/%zu effective\"];\n",
                    static_cast<unsigned long long>(id), static_cast<unsigned long long>(id),
                    s.action, s.program.effective_size(), s.program.code().size());
      else
        std::printf("  s%llu [label=\"symbiont %llu\\n%d/%zu effective\"];\n  s%llu -> h%llu;\n",
                    static_cast<unsigned long long>(id), static_cast<unsigned long long>(id),
                    s.program.effective_size(), s.program.code().size(),
                    static_cast<unsigned long long>(id),
                    static_cast<unsigned long long>(levels[static_cast<std::size_t>(p.level - 1)]
                                                        .hosts[static_cast<std::size_t>(s.action)]
                                                        .id));
    }
  }
  std::printf("}\n");
}

// Sensors on the left, outputs on the right; disabled links dashed, recurrent ones red.
void print_neat_dot(const neat::Genome& g) {
  std::printf("digraph genome {\n  rankdir=LR;\n");
  for (const auto& n : g.nodes) {
    const char* shape =
        n.kind == neat::NodeKind::hidden ? "circle" : (n.sensor() ? "box" : "doublecircle");
    const char* what = n.kind == neat::NodeKind::input    ? "in"
                       : n.kind == neat::NodeKind::bias   ? "bias"
                       : n.kind == neat::NodeKind::output ? "out"
                                                          : "";
    std::printf("  n%d [shape=%s, label=\"%s %d\"];\n", n.id, shape, what, n.id);
  }
  for (const auto& l : g.links)
    std::printf("  n%d -> n%d [label=\"%.3g\"%s%s];\n", l.in, l.out, l.weight,
                l.enabled ? "" : ", style=dashed", l.recurrent ? ", color=red" : "");
  std::printf("}\n");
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
  if (!dot)
    print_summary(f, path);
  else if (f.sbb)
    print_sbb_dot(*f.sbb);
  else if (f.neat)
    print_neat_dot(*f.neat);
  else
    throw UsageError("testbed inspect --dot: a Sarsa value function has no graph to draw (" + path +
                     ")");
  return 0;
}

}  // namespace testbed::cli
