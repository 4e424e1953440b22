// A reduced calibration against the rcssserver measurements of specs/keepaway.md section 7
// (v19, all noise on, 3v2 on 20 x 20): 1000 episodes per baseline here, 4000 for the
// README's table (`testbed keepaway eval --episodes 4000`).
//
// The issue asks for every mean within 10 % of rcssserver. This simulator meets that for
// Random only (README, "Keepaway calibration"): Always Hold runs about 34 % long and
// Hand-coded about 22 % short. This test pins what holds today, so a change that makes
// fidelity worse fails: the ordering of the baselines, each mean within 40 % of the
// server's, and each out/taken split within 12 points. The margins are 3 standard errors
// of our own means (1000-episode standard errors are about 0.05-0.19 s).
#include <gtest/gtest.h>

#include <cmath>

#include "evolve/baseline_policies.hpp"
#include "evolve/evaluate.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::keepaway {
namespace {

struct Stats {
  double mean = 0, se = 0, out = 0;
};

Stats measure(Baseline b, std::size_t n) {
  const Params p;
  const KeepawayTask task(p);
  auto factory = [&](std::size_t i) -> std::unique_ptr<Policy> {
    return std::make_unique<KeepawayBaselinePolicy>(b, p, Rng::stream(2026, {i, 1}));
  };
  const auto outcomes = evaluate_episodes(task, factory, n, 2026, 2);
  Stats s;
  double sq = 0;
  for (const Outcome& o : outcomes) {
    s.mean += o.simulated_s / n;
    s.out += (o.end_cause == "out") / static_cast<double>(n);
  }
  for (const Outcome& o : outcomes) sq += (o.simulated_s - s.mean) * (o.simulated_s - s.mean);
  s.se = std::sqrt(sq / (n - 1.0) / n);
  return s;
}

TEST(KeepawayCalibration, ReducedRunAgainstRcssserver) {
  const std::size_t n = 1000;
  const Stats hold = measure(Baseline::always_hold, n);
  const Stats random = measure(Baseline::random, n);
  const Stats hand = measure(Baseline::hand_coded, n);
  // Ordering, each gap at least 3 combined standard errors.
  EXPECT_GT(random.mean - hold.mean, 3 * std::hypot(random.se, hold.se));
  EXPECT_GT(hand.mean - random.mean, 3 * std::hypot(hand.se, random.se));
  // Within 40 % of the server (2.91 s, 5.08 s, 11.3 s), widened by 3 of our s.e.
  struct Ref {
    const Stats& ours;
    double mean, out;
    const char* name;
  };
  for (const Ref& r : {Ref{hold, 2.91, 0.51, "always-hold"}, Ref{random, 5.08, 0.25, "random"},
                       Ref{hand, 11.3, 0.56, "hand-coded"}}) {
    EXPECT_NEAR(r.ours.mean, r.mean, 0.4 * r.mean + 3 * r.ours.se) << r.name;
    // The split: binomial s.e. of a fraction over 1000 episodes is <= 0.016.
    EXPECT_NEAR(r.ours.out, r.out, 0.12 + 3 * 0.016) << r.name;
  }
}

}  // namespace
}  // namespace testbed::keepaway
