#include "sims/keepaway/episode_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace testbed::keepaway {

namespace {

constexpr double kReach = 1.085;      // m, kickable distance (player + ball + margin)
constexpr double kSlowRelease = 1.0;  // m/cycle
constexpr double kCycleS = 0.1;

Vec2 vec(double x, double y) { return Vec2{x, y}; }

// Of players 0 .. count-1, the one nearest the ball within reach in frame f, or -1.
int nearest_in_reach(const EpisodeFrames& e, long f, int count) {
  int best = -1;
  double best_d = kReach;
  const auto& ps = e.players[static_cast<std::size_t>(f)];
  for (int i = 0; i < count; ++i) {
    const double d = ps[static_cast<std::size_t>(i)].dist(e.ball[static_cast<std::size_t>(f)]);
    if (d <= best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

// The player nearest the ball within reach, or -1.
int toucher(const EpisodeFrames& e, long f) { return nearest_in_reach(e, f, e.keepers + e.takers); }
// The keeper nearest the ball within its reach, or -1.
int holder(const EpisodeFrames& e, long f) { return nearest_in_reach(e, f, e.keepers); }

struct Release {
  long frame;  // the frame just after the kick
  int kicker;
  int next;      // next toucher, -1 for the episode's end
  long cycles;   // until the next touch (or the end)
  double speed;  // m/cycle in the step of the kick
};

std::vector<Release> releases(const EpisodeFrames& e) {
  std::vector<Release> out;
  const long d = e.cycles();
  for (long step = 1; step < d; ++step) {  // the kick of step s shows in frame s
    for (int k : e.kickers[static_cast<std::size_t>(step - 1)]) {
      if (k >= e.keepers) continue;
      const Vec2 ball = e.ball[static_cast<std::size_t>(step)];
      if (e.players[static_cast<std::size_t>(step)][static_cast<std::size_t>(k)].dist(ball) <=
          kReach)
        continue;
      Release r{step, k, -1, d - step, ball.dist(e.ball[static_cast<std::size_t>(step - 1)])};
      for (long f = step + 1; f < d; ++f) {
        const int t = toucher(e, f);
        if (t >= 0) {
          r.next = t;
          r.cycles = f - step;
          break;
        }
      }
      out.push_back(r);
    }
  }
  return out;
}

// Which phase an episode ends in, from its last frame and its last release.
enum class EndPhase { keeper_holds, taker_holds, after_release, loose_other };

EndPhase end_phase(const EpisodeFrames& e, const std::vector<Release>& rel) {
  const long last = e.cycles() - 1;
  const int t = toucher(e, last);
  if (t >= 0) return t < e.keepers ? EndPhase::keeper_holds : EndPhase::taker_holds;
  if (!rel.empty() && rel.back().next < 0) return EndPhase::after_release;
  return EndPhase::loose_other;
}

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

namespace {

// The statistics episode_statistics returns, in its order.
enum Statistic : std::size_t {
  duration,
  out_fraction,
  passes,
  releases_rate,
  outcome_keeper,
  outcome_taker,
  outcome_self,
  outcome_end,
  slow_taker,
  slow_self,
  slow_cycles,
  flight,
  nearest_taker,
  spread,
  keeper_speed,
  taker_speed,
  loss_holding,
  loss_taker,
  loss_release,
  loss_other,
  count
};

std::vector<StatisticValue> named_statistics() {
  std::vector<StatisticValue> v(count);
  v[duration] = {"duration mean", "s", {}};
  v[out_fraction] = {"out fraction", "frac", {}};
  v[passes] = {"completed passes / s", "1/s", {}};
  v[releases_rate] = {"releases / s", "1/s", {}};
  v[outcome_keeper] = {"release outcome: keeper", "frac", {}};
  v[outcome_taker] = {"release outcome: taker", "frac", {}};
  v[outcome_self] = {"release outcome: self", "frac", {}};
  v[outcome_end] = {"release outcome: end", "frac", {}};
  v[slow_taker] = {"slow release outcome: taker", "frac", {}};
  v[slow_self] = {"slow release outcome: self", "frac", {}};
  v[slow_cycles] = {"slow release: cycles to the next touch", "cycles", {}};
  v[flight] = {"pass flight time (completed)", "cycles", {}};
  v[nearest_taker] = {"nearest taker to the holder", "m", {}};
  v[spread] = {"keeper spread (mean pairwise distance)", "m", {}};
  v[keeper_speed] = {"keeper speed", "m/cycle", {}};
  v[taker_speed] = {"taker speed", "m/cycle", {}};
  v[loss_holding] = {"loss rate: a keeper holds", "1/s", {}};
  v[loss_taker] = {"loss rate: a taker holds", "1/s", {}};
  v[loss_release] = {"loss rate: after a release, untouched", "1/s", {}};
  v[loss_other] = {"loss rate: loose otherwise", "1/s", {}};
  return v;
}

// What the releases of an episode of `seconds` add: passes, outcomes, slow releases,
// flight times.
void add_release_statistics(const EpisodeFrames& e, const std::vector<Release>& rel, double seconds,
                            std::vector<StatisticValue>& v) {
  double completed = 0, by_keeper = 0, by_taker = 0, by_self = 0, by_end = 0;
  double slow = 0, slow_by_taker = 0, slow_by_self = 0, slow_wait = 0, slow_touched = 0;
  double flight_sum = 0;
  for (const Release& r : rel) {
    const bool keeper = r.next >= 0 && r.next < e.keepers && r.next != r.kicker;
    completed += keeper;
    by_keeper += keeper;
    by_taker += r.next >= e.keepers;
    by_self += r.next == r.kicker;
    by_end += r.next < 0;
    if (keeper) flight_sum += static_cast<double>(r.cycles);
    if (r.speed < kSlowRelease) {
      ++slow;
      slow_by_taker += r.next >= e.keepers;
      slow_by_self += r.next == r.kicker;
      if (r.next >= 0) {
        slow_wait += static_cast<double>(r.cycles);
        ++slow_touched;
      }
    }
  }
  const double n = static_cast<double>(rel.size());
  v[passes].ratio.add(completed, seconds);
  v[releases_rate].ratio.add(n, seconds);
  v[outcome_keeper].ratio.add(by_keeper, n);
  v[outcome_taker].ratio.add(by_taker, n);
  v[outcome_self].ratio.add(by_self, n);
  v[outcome_end].ratio.add(by_end, n);
  v[slow_taker].ratio.add(slow_by_taker, slow);
  v[slow_self].ratio.add(slow_by_self, slow);
  v[slow_cycles].ratio.add(slow_wait, slow_touched);
  v[flight].ratio.add(flight_sum, completed);
}

// What the players' positions add, over the episode's `d` cycles: the nearest taker to the
// holder, the keepers' spread, the players' speeds.
void add_position_statistics(const EpisodeFrames& e, long d, std::vector<StatisticValue>& v) {
  double near_sum = 0, near_n = 0, spread_sum = 0, kspeed = 0, tspeed = 0;
  for (long f = 0; f < d; ++f) {
    const auto& ps = e.players[static_cast<std::size_t>(f)];
    const int h = holder(e, f);
    if (h >= 0) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int t = e.keepers; t < e.keepers + e.takers; ++t)
        nearest = std::min(nearest,
                           ps[static_cast<std::size_t>(t)].dist(ps[static_cast<std::size_t>(h)]));
      near_sum += nearest;
      ++near_n;
    }
    double pair_sum = 0, pairs = 0;
    for (int a = 0; a < e.keepers; ++a)
      for (int b = a + 1; b < e.keepers; ++b) {
        pair_sum += ps[static_cast<std::size_t>(a)].dist(ps[static_cast<std::size_t>(b)]);
        ++pairs;
      }
    spread_sum += pairs > 0 ? pair_sum / pairs : 0.0;
    if (f > 0) {
      const auto& prev = e.players[static_cast<std::size_t>(f - 1)];
      for (int i = 0; i < e.keepers + e.takers; ++i) {
        const double s = ps[static_cast<std::size_t>(i)].dist(prev[static_cast<std::size_t>(i)]);
        (i < e.keepers ? kspeed : tspeed) += s;
      }
    }
  }
  v[nearest_taker].ratio.add(near_sum, near_n);
  v[spread].ratio.add(spread_sum, static_cast<double>(d));
  v[keeper_speed].ratio.add(kspeed, static_cast<double>((d - 1) * e.keepers));
  v[taker_speed].ratio.add(tspeed, static_cast<double>((d - 1) * e.takers));
}

}  // namespace

std::vector<StatisticValue> episode_statistics(const std::vector<EpisodeFrames>& episodes) {
  std::vector<StatisticValue> v = named_statistics();
  for (const EpisodeFrames& e : episodes) {
    const long d = e.cycles();
    if (d < 2) continue;
    const double seconds = static_cast<double>(d) * kCycleS;
    v[duration].ratio.add(seconds, 1);
    v[out_fraction].ratio.add(e.out ? 1 : 0, 1);
    const std::vector<Release> rel = releases(e);
    add_release_statistics(e, rel, seconds, v);
    add_position_statistics(e, d, v);
    const EndPhase phase = end_phase(e, rel);
    v[loss_holding].ratio.add(phase == EndPhase::keeper_holds, seconds);
    v[loss_taker].ratio.add(phase == EndPhase::taker_holds, seconds);
    v[loss_release].ratio.add(phase == EndPhase::after_release, seconds);
    v[loss_other].ratio.add(phase == EndPhase::loose_other, seconds);
  }
  return v;
}

}  // namespace testbed::keepaway
