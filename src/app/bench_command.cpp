// testbed bench NAME: costs as ratios against baselines measured in the same run. The
// tasks' benchmarks come from the task registry (TaskCommands::bench); train and render
// measure the evolutionary machinery and the renderer.
#include <algorithm>
#include <vector>

#include "app/args.hpp"
#include "app/bench_kit.hpp"
#include "app/commands.hpp"
#include "app/render_bench.hpp"
#include "app/task_commands.hpp"
#include "app/train_bench.hpp"

namespace testbed::cli {

namespace {

// `testbed bench train|render [--repeats N] [--json]` (at most 5 rounds: each is long).
int machinery_bench(std::span<const std::string> args, const std::string& name,
                    const std::string& summary, int (*bench)(int repeats, bool json)) {
  ArgParser parser("testbed bench " + name, summary);
  int repeats = 5;
  bool json = false;
  add_bench_flags(parser, repeats, json);
  if (!parser.parse(args)) return 0;
  return bench(std::min(repeats, 5), json);
}

}  // namespace

int bench_command(std::span<const std::string> args) {
  std::vector<Subcommand> benches;
  for (const TaskCommands* t : task_commands())
    if (t->bench) benches.push_back({t->name, t->bench_summary, t->bench});
  const std::string train =
      "keepaway SBB training decisions per second against hand-coded keepaway eval";
  const std::string render =
      "drawing, read-back, PNG and MP4 encoding against an empty clear and a bare ffmpeg pipe";
  benches.push_back({"train", train, [&](std::span<const std::string> rest) {
                       return machinery_bench(rest, "train", train + ".", train_bench);
                     }});
  benches.push_back({"render", render, [&](std::span<const std::string> rest) {
                       return machinery_bench(rest, "render", render + ".", render_bench);
                     }});
  return run_subcommand("testbed bench", benches, args, "benchmark");
}

}  // namespace testbed::cli
