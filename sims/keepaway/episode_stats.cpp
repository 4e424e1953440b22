#include "sims/keepaway/episode_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace testbed::keepaway {

namespace {

Vec2 vec(double x, double y) { return Vec2{x, y}; }

}  // namespace

void Ratio::add(double n, double d) {
  num += n;
  den += d;
  nums.push_back(n);
  dens.push_back(d);
}

double Ratio::se() const {
  const std::size_t k = nums.size();
  if (k < 2 || den <= 0) return 0.0;
  const double m = mean();
  double s = 0;
  for (std::size_t i = 0; i < k; ++i) s += (nums[i] - m * dens[i]) * (nums[i] - m * dens[i]);
  return std::sqrt(s * static_cast<double>(k) / static_cast<double>(k - 1)) / den;
}

std::vector<EpisodeFrames> episodes_from_log(const rcss::ReferenceRun& run) {
  std::vector<EpisodeFrames> out;
  const int k = run.episodes.keepers, t = run.episodes.takers;
  bool first = true;
  for (const rcss::EpisodeRecord& r : run.episodes.episodes) {
    if (first) {
      first = false;
      continue;
    }
    bool complete = true;
    for (long c = r.start; c <= r.end && complete; ++c) complete = run.game.at(c) != nullptr;
    if (!complete) continue;  // the log stops inside this episode
    EpisodeFrames e;
    e.keepers = k;
    e.takers = t;
    e.length = run.episodes.length;
    e.width = run.episodes.width;
    e.out = r.cause == 'o';
    for (long c = r.start; c < r.end; ++c) {
      const rcss::Show& s = *run.game.at(c);
      e.ball.push_back(vec(s.ball.x, s.ball.y));
      std::vector<Vec2> ps;
      for (const rcss::LoggedPlayer& p : s.players) ps.push_back(vec(p.x, p.y));
      e.players.push_back(std::move(ps));
    }
    for (long c = r.start + 1; c <= r.end; ++c) {
      const rcss::Show& a = *run.game.at(c - 1);
      const rcss::Show& b = *run.game.at(c);
      std::vector<int> kicked;
      for (std::size_t i = 0; i < b.players.size(); ++i)
        if (b.players[i].kicks > a.players[i].kicks) kicked.push_back(static_cast<int>(i));
      e.kickers.push_back(std::move(kicked));
    }
    out.push_back(std::move(e));
  }
  return out;
}

EpisodeFrames episode_from_trajectory(const KeepawayTrajectory& t) {
  EpisodeFrames e;
  e.keepers = t.keepers;
  e.takers = t.takers;
  e.length = t.length;
  e.width = t.width;
  e.out = t.end_cause == "out";
  const std::size_t d = t.frames.empty() ? 0 : t.frames.size() - 1;
  for (std::size_t f = 0; f < d; ++f) {
    e.ball.push_back(vec(t.frames[f].ball_x, t.frames[f].ball_y));
    std::vector<Vec2> ps;
    for (const PlayerPose& p : t.frames[f].players) ps.push_back(vec(p.x, p.y));
    e.players.push_back(std::move(ps));
  }
  for (std::size_t f = 1; f <= d; ++f) e.kickers.push_back(t.frames[f].kickers);
  return e;
}

}  // namespace testbed::keepaway
