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

// Whole cycles of one configuration: episodes back to back, the hand-coded policy choosing.
class CycleRunner {
 public:
  explicit CycleRunner(const Params& params) : params_(params), episode_(params_) {
    episode_.reset({}, Rng::stream(1, {next_episode_++}));
  }
  // Returns the cycles actually run (the last step may run a few past `cycles`).
  long run(int cycles) {
    long done = 0;
    while (done < cycles) {
      if (episode_.done()) {
        episode_.reset({}, Rng::stream(1, {next_episode_++}));
        done += episode_.cycles();
      } else {
        const long before = episode_.cycles();
        episode_.step(baseline_action(Baseline::hand_coded, episode_.observation(), params_,
                                      policy_rng_));
        done += episode_.cycles() - before;
      }
    }
    return done;
  }
  // Nanoseconds a cycle over about `cycles` of them.
  double time(int cycles) {
    const double t0 = now_ns();
    const long ran = run(cycles);
    return (now_ns() - t0) / static_cast<double>(ran);
  }
  const KeepawayEpisode& episode() const { return episode_; }

 private:
  Params params_;
  KeepawayEpisode episode_;
  Rng policy_rng_{1};
  std::uint64_t next_episode_ = 0;
};

}  // namespace

KeepawayBenchReport run_keepaway_benchmark(const KeepawayBenchOptions& options) {
  const Params params;  // defaults: 3v2, 20 x 20, v19, all noise on
  Params restricted = params;
  restricted.vision.visible_angle = 90.0;
  CycleRunner full(params), narrow(restricted);
  const KeepawayEpisode& episode = full.episode();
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
  full.run(options.cycles_per_chunk / 10);
  narrow.run(options.cycles_per_chunk / 10);
  run_raw(options.cycles_per_chunk / 10);
  std::vector<double> cycle_ns, raw_ns, narrow_ns, ratios;
  for (int r = 0; r < options.repeats; ++r) {
    cycle_ns.push_back(full.time(options.cycles_per_chunk));
    narrow_ns.push_back(narrow.time(options.cycles_per_chunk));
    ratios.push_back(narrow_ns.back() / cycle_ns.back());
    const double t0 = now_ns();
    run_raw(options.cycles_per_chunk);
    raw_ns.push_back((now_ns() - t0) / options.cycles_per_chunk);
  }
  KeepawayBenchReport rep;
  rep.cycle_best_ns = *std::min_element(cycle_ns.begin(), cycle_ns.end());
  rep.cycle_median_ns = median(cycle_ns);
  rep.raw_best_ns = *std::min_element(raw_ns.begin(), raw_ns.end());
  rep.raw_median_ns = median(raw_ns);
  rep.x_realtime_best = 1e8 / rep.cycle_best_ns;  // 100 ms of simulated time per cycle
  rep.restricted_best_ns = *std::min_element(narrow_ns.begin(), narrow_ns.end());
  rep.restricted_median_ns = median(narrow_ns);
  rep.restricted_over_full_best = rep.restricted_best_ns / rep.cycle_best_ns;
  rep.restricted_over_full_median = median(ratios);
  return rep;
}

}  // namespace testbed::keepaway
