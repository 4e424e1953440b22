#include "app/train_bench.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "app/bench_kit.hpp"
#include "core/json_file.hpp"
#include "core/stats.hpp"
#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "evolve/training/trainer.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::cli {

namespace {

namespace fs = std::filesystem;

// quick.toml's algorithm on one level, with a minimal champion protocol (its games are
// simulator time but not training decisions, so it would only blur the ratio).
constexpr const char* kBenchConfig = R"([train]
task = "keepaway"
levels = 1
generations = 6
[sbb]
hosts = 40
gap = 20
[fitness]
games = 5
history = 50
[protocol]
report_at = []
host_games = 1
test_games = 1
other_fields = []
)";

struct Rate {
  double decisions = 0, simulated_s = 0, wall = 0;
  double per_s() const { return decisions / wall; }
  double x_realtime() const { return simulated_s / wall; }
};

Rate time_training(int repeat) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("testbed-bench-train-" + std::to_string(::getpid()) + "-" + std::to_string(repeat));
  fs::remove_all(dir);
  run::TrainOptions options;
  options.dir = dir;
  options.quiet = true;
  const auto t0 = std::chrono::steady_clock::now();
  run::train_new(kBenchConfig, options);
  Rate r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Json summary = read_json_file(dir / "summary.json");
  r.decisions = static_cast<double>(summary["decisions"].get<std::int64_t>());
  r.simulated_s = 3600.0 * summary["sim_hours"].get<double>();
  fs::remove_all(dir);
  return r;
}

Rate time_hand_coded(int episodes, int repeat) {
  const keepaway::Params params;
  const keepaway::KeepawayTask task(params);
  const auto t0 = std::chrono::steady_clock::now();
  const auto outcomes = evaluate_episodes(
      task,
      [&](std::size_t i) {
        return std::make_unique<KeepawayBaselinePolicy>(keepaway::Baseline::hand_coded, params,
                                                        Rng::stream(7, {i, 1}));
      },
      static_cast<std::size_t>(episodes), 1000 + static_cast<std::uint64_t>(repeat), 1);
  Rate r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const Outcome& o : outcomes) {
    r.decisions += static_cast<double>(o.decisions);
    r.simulated_s += o.simulated_s;
  }
  return r;
}

}  // namespace

int train_bench(int repeats, bool json) {
  std::vector<double> train, eval, ratio, sim_ratio;
  for (int k = 0; k < repeats; ++k) {
    const Rate t = time_training(k);
    const Rate e = time_hand_coded(400, k);
    train.push_back(t.per_s());
    eval.push_back(e.per_s());
    ratio.push_back(t.per_s() / e.per_s());
    sim_ratio.push_back(t.x_realtime() / e.x_realtime());
  }
  const double best = *std::max_element(ratio.begin(), ratio.end()), med = median(ratio);
  const double sim_best = *std::max_element(sim_ratio.begin(), sim_ratio.end()),
               sim_med = median(sim_ratio);
  if (json) {
    print_bench_json("train", repeats,
                     {{"train_decisions_per_s_median", median(train)},
                      {"eval_decisions_per_s_median", median(eval)},
                      {"ratio_best", best},
                      {"ratio_median", med},
                      {"simulated_s_ratio_best", sim_best},
                      {"simulated_s_ratio_median", sim_med}});
    return 0;
  }
  std::printf(
      "train benchmark: keepaway SBB training (40 hosts, 5 games each, 6 generations, fitness "
      "sharing,\n"
      "checkpoint every generation) against hand-coded keepaway eval (400 episodes), 1 thread, %d "
      "rounds\n",
      repeats);
  std::printf("  training  %10.0f decisions/s (median)\n", median(train));
  std::printf("  eval      %10.0f decisions/s (median)\n", median(eval));
  std::printf("  training / eval: best %.2f, median %.2f (target >= 0.8)\n", best, med);
  std::printf("  simulated seconds per wall second, training / eval: best %.2f, median %.2f\n",
              sim_best, sim_med);
  std::printf(
      "  (decisions come once per cycle while a keeper holds the ball, so a policy that holds "
      "less\n"
      "   decides less often per simulated second; the second ratio compares the simulator's "
      "work)\n");
  return 0;
}

}  // namespace testbed::cli
