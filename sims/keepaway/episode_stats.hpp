#pragma once
// Per-episode statistics of keepaway, computed the same way from an rcssserver game log
// and from our own recorded episodes, so that the two simulators can be set side by side
// (the keepaway cross-validation). An episode is seen as the server logs it: the positions
// of cycles 0 .. D-1 (the server's show of the last cycle is the next reset) and, for each
// step 1 .. D, which players kicked.
//
// Definitions (shared/reference/keepaway-rcss/README.md "Compare" uses the same ones):
// the kickable distance is 1.085 m; a *release* is a keeper kick after which the ball
// lies outside that keeper's reach; its outcome is the next player within reach of the
// ball (another keeper: a completed pass; a taker; the kicker itself) or the episode's
// end; a *slow* release leaves at under 1 m/cycle. The *holder* of a frame is the keeper
// nearest the ball when it is within that keeper's reach. Loss rates divide the episodes
// that end in each phase by the seconds played.
#include <string>
#include <vector>

#include "sims/keepaway/rcss_log.hpp"
#include "sims/keepaway/vec2.hpp"
#include "trajectory/keepaway.hpp"

namespace testbed::keepaway {

struct EpisodeFrames {
  int keepers = 0, takers = 0;
  double length = 20.0, width = 20.0;      // the region, m
  bool out = false;                        // ended out of bounds (else taken)
  std::vector<Vec2> ball;                  // frames 0 .. D-1
  std::vector<std::vector<Vec2>> players;  // frames 0 .. D-1, keepers then takers
  std::vector<std::vector<int>> kickers;   // steps 1 .. D (index step - 1)
  long cycles() const { return static_cast<long>(ball.size()); }
};

// The episodes of a reference run whose every cycle is in its game log; the run's first
// episode is dropped, as compare.py drops it (it starts from the server's kick-off).
std::vector<EpisodeFrames> episodes_from_log(const rcss::ReferenceRun& run);
// Our recorded episode, its extra last frame dropped to match.
EpisodeFrames episode_from_trajectory(const KeepawayTrajectory& t);

// One statistic as a ratio of per-episode sums (episodes are the clusters).
struct Ratio {
  double num = 0, den = 0;         // totals
  std::vector<double> nums, dens;  // per episode
  void add(double n, double d);    // one episode's contribution
  double mean() const { return den > 0 ? num / den : 0.0; }
  double se() const;  // delta method, episodes as clusters
};

struct StatisticValue {
  std::string name, unit;
  Ratio ratio;
};

// Every statistic of compare.py's table but the three about command execution (which need
// the server's counters), and the drop balls per episode, in a fixed order, over a set of
// episodes (cycles of 0.1 s): episode_table.cpp.
std::vector<StatisticValue> episode_statistics(const std::vector<EpisodeFrames>& episodes);

// Whether a statistic is ours alone, not one of compare.py's ("drop balls / episode").
bool is_ours_only(const std::string& name);

}  // namespace testbed::keepaway
