// A reduced calibration against rcssserver 19 (3v2 on 20 x 20, all noise on): 1000
// episodes per baseline and profile here, 4000 for the README's table (`testbed keepaway
// eval --episodes 4000 --session [--profile v15]`). The reference is the framework's
// sayfix build (shared/reference/keepaway-rcss, README "What was found"): on the server's
// v19 defaults for the v19 profile, and with server::min_dash_power=-100 (the pre-17 dash)
// for v15.
//
// Targets (the cross-validation issue): each mean within 10 % of the server's, each
// out/taken split within 10 points, both widened by 3 standard errors of the difference
// (ours over 1000 episodes and the server's); all met. No episode may last longer than
// 300 s (the reference's longest of about 8 000 is 58.5 s): without rcssserver's drop-ball
// rule a few Always Hold episodes on v19 never ended (README "Keepaway calibration").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "evolve/arenas/keepaway_baseline_policy.hpp"
#include "evolve/arenas/keepaway_session.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "evolve/play/episode_stats.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::keepaway {
namespace {

struct Stats {
  double mean = 0, se = 0, out = 0;
  double longest = 0;  // s
};

Stats measure(Profile profile, Baseline b, std::size_t n) {
  Params p;
  p.profile = profile;
  p.server = ServerParams::for_profile(profile);
  auto factory = [&](std::size_t i) -> std::unique_ptr<Policy> {
    return std::make_unique<KeepawayBaselinePolicy>(b, p, Rng::stream(2026, {i, 1}));
  };
  // Back to back, as the server's runs are (its drop-ball count runs across resets).
  const std::vector<Outcome> outcomes = play_keepaway_session(p, factory, 2026, n);
  const EpisodeStats summary = summarise(outcomes);
  Stats s{summary.mean, summary.se, summary.out};
  for (const Outcome& o : outcomes) s.longest = std::max(s.longest, o.simulated_s);
  return s;
}

// The standard error of a fraction p over n episodes.
double binomial_se(double p, double n) { return std::sqrt(p * (1.0 - p) / n); }

struct Server {
  double mean, se, out, n;  // mean and s.e. (s), out fraction, episodes
};

struct Reference {
  Server hold, random, hand;
};

constexpr std::size_t kEpisodes = 1000;

double mean_tolerance(const Stats& ours, const Server& s, double fraction) {
  return fraction * s.mean + 3 * std::hypot(ours.se, s.se);
}
double split_tolerance(const Stats& ours, const Server& s, double points) {
  return points + 3 * std::hypot(binomial_se(ours.out, kEpisodes), binomial_se(s.out, s.n));
}

struct Measured {
  Stats hold, random, hand;
};

Measured measure_all(Profile profile) {
  return {measure(profile, Baseline::always_hold, kEpisodes),
          measure(profile, Baseline::random, kEpisodes),
          measure(profile, Baseline::hand_coded, kEpisodes)};
}

void expect_means_within(const Measured& m, const Reference& r) {
  EXPECT_NEAR(m.hold.mean, r.hold.mean, mean_tolerance(m.hold, r.hold, 0.10));
  EXPECT_NEAR(m.random.mean, r.random.mean, mean_tolerance(m.random, r.random, 0.10));
  EXPECT_NEAR(m.hand.mean, r.hand.mean, mean_tolerance(m.hand, r.hand, 0.10)) << m.hand.mean;
  // Ordering, each gap at least 3 combined standard errors.
  EXPECT_GT(m.random.mean - m.hold.mean, 3 * std::hypot(m.random.se, m.hold.se));
  EXPECT_GT(m.hand.mean - m.random.mean, 3 * std::hypot(m.hand.se, m.random.se));
}

TEST(KeepawayCalibration, V19AgainstRcssserver19) {
  // data/sayfix-{hold,rand,hand}-20: 3.04 +- 0.07 s (45 % out, 351 episodes), 5.29 +- 0.09
  // (29 %, 352), 12.19 +- 0.34 (54 %, 600).
  const Reference r{{3.04, 0.07, 0.45, 351}, {5.29, 0.09, 0.29, 352}, {12.19, 0.34, 0.54, 600}};
  const Measured m = measure_all(Profile::v19);
  expect_means_within(m, r);
  EXPECT_NEAR(m.hold.out, r.hold.out, split_tolerance(m.hold, r.hold, 0.10));
  EXPECT_NEAR(m.random.out, r.random.out, split_tolerance(m.random, r.random, 0.10));
  EXPECT_NEAR(m.hand.out, r.hand.out, split_tolerance(m.hand, r.hand, 0.10));
  for (const Stats* b : {&m.hold, &m.random, &m.hand}) EXPECT_LE(b->longest, 300.0);
}

TEST(KeepawayCalibration, V15AgainstRcssserverWithThePre17Dash) {
  // data/sayfix-mindash-{hold,rand,hand}-20: 3.02 +- 0.06 s (63 % out, 354 episodes),
  // 5.63 +- 0.10 (8 %, 350), 17.44 +- 0.53 (60 %, 600).
  const Reference r{{3.02, 0.06, 0.63, 354}, {5.63, 0.10, 0.08, 350}, {17.44, 0.53, 0.60, 600}};
  const Measured m = measure_all(Profile::v15);
  expect_means_within(m, r);
  EXPECT_NEAR(m.hold.out, r.hold.out, split_tolerance(m.hold, r.hold, 0.10)) << m.hold.out;
  EXPECT_NEAR(m.random.out, r.random.out, split_tolerance(m.random, r.random, 0.10));
  EXPECT_NEAR(m.hand.out, r.hand.out, split_tolerance(m.hand, r.hand, 0.10));
  for (const Stats* b : {&m.hold, &m.random, &m.hand}) EXPECT_LE(b->longest, 300.0);
}

}  // namespace
}  // namespace testbed::keepaway
