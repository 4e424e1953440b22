#include "sims/keepaway/benchmark.hpp"

#include <algorithm>
#include <chrono>

#include "core/stats.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::keepaway {

namespace {

double now_ns() {
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

KeepawayBenchReport run_keepaway_benchmark(const KeepawayBenchOptions& options) {
  const Params params;  // defaults: 3v2, 20 x 20, v19, all noise on
  KeepawayEpisode episode(params);
  Rng policy_rng(1);
  std::uint64_t next_episode = 0;
  episode.reset({}, Rng::stream(1, {next_episode++}));
  // Whole cycles: episodes back to back, the hand-coded policy choosing.
  // Returns the cycles actually run (the last step may run a few past `cycles`).
  auto run_cycles = [&](int cycles) {
    long done = 0;
    while (done < cycles) {
      if (episode.done()) {
        episode.reset({}, Rng::stream(1, {next_episode++}));
        done += episode.cycles();
      } else {
        const long before = episode.cycles();
        episode.step(baseline_action(Baseline::hand_coded, episode.observation(), params, policy_rng));
        done += episode.cycles() - before;
      }
    }
    return done;
  };
  // The raw baseline: the same bodies with the positions and velocities of live play,
  // stepped by Box2D alone (the same two substeps), refreshed from the episode every
  // 100 cycles so they stay together as players do.
  World raw(params);
  auto run_raw = [&](int cycles) {
    for (int c = 0; c < cycles; ++c) {
      if (c % 100 == 0) raw.copy_state(episode.world());
      raw.step_box2d_only();
    }
  };
  run_cycles(options.cycles_per_chunk / 10);
  run_raw(options.cycles_per_chunk / 10);
  std::vector<double> cycle_ns, raw_ns;
  for (int r = 0; r < options.repeats; ++r) {
    double t0 = now_ns();
    const long ran = run_cycles(options.cycles_per_chunk);
    cycle_ns.push_back((now_ns() - t0) / static_cast<double>(ran));
    t0 = now_ns();
    run_raw(options.cycles_per_chunk);
    raw_ns.push_back((now_ns() - t0) / options.cycles_per_chunk);
  }
  KeepawayBenchReport rep;
  rep.cycle_best_ns = *std::min_element(cycle_ns.begin(), cycle_ns.end());
  rep.cycle_median_ns = median(cycle_ns);
  rep.raw_best_ns = *std::min_element(raw_ns.begin(), raw_ns.end());
  rep.raw_median_ns = median(raw_ns);
  rep.x_realtime_best = 1e8 / rep.cycle_best_ns;  // 100 ms of simulated time per cycle
  return rep;
}

}  // namespace testbed::keepaway
