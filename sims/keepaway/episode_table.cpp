// The statistics of keepaway episodes, one for each row of the reference's compare.py
// table (shared/reference/keepaway-rcss/compare.py, episode_stats) but the three about
// command execution, which need the server's counters: the same definitions, so a
// statistic of ours and the server's mean the same thing; and one of ours, the drop balls
// per episode. Every one is a ratio of per-episode sums, episodes as clusters.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "sims/keepaway/episode_stats.hpp"

namespace testbed::keepaway {

namespace {

constexpr double kReach = 1.085;      // m, kickable distance (player + ball + margin)
constexpr double kSlowRelease = 1.0;  // m/cycle
constexpr double kFastRelease = 1.5;  // m/cycle
constexpr double kAimMinSpeed = 0.3;  // m/cycle: releases slower than this have no aim
constexpr double kCycleS = 0.1;
constexpr const char* kDropBalls = "drop balls / episode";  // ours alone (is_ours_only)

// Every statistic, in the table's order: name and unit.
constexpr std::pair<const char*, const char*> kStatistics[] = {
    {"duration mean", "s"},
    {"out fraction", "frac"},
    {"keeper kicks / s", "1/s"},
    {"taker kicks / s", "1/s"},
    {"keeper kicks / episode", ""},
    {"releases / s", "1/s"},
    {"completed passes / episode", ""},
    {"completed passes / s", "1/s"},
    {"release outcome: keeper", "frac"},
    {"release outcome: taker", "frac"},
    {"release outcome: self", "frac"},
    {"release outcome: end", "frac"},
    {"slow releases (ball < 1 m/cycle) / s", "1/s"},
    {"slow release outcome: self", "frac"},
    {"slow release outcome: taker", "frac"},
    {"slow release: cycles until next touch", "cycles"},
    {"fast release (>= 1.5 m/cycle) outcome: keeper", "frac"},
    {"fast release (>= 1.5 m/cycle) outcome: taker", "frac"},
    {"fast release (>= 1.5 m/cycle) outcome: end", "frac"},
    {"pass flight time (completed)", "cycles"},
    {"ball speed after release kick", "m/cycle"},
    {"ball speed after release kick (completed)", "m/cycle"},
    {"pass length (completed)", "m"},
    {"nearest taker to kicker at release", "m"},
    {"2nd taker to kicker at release", "m"},
    {"kicks per release (same keeper spell)", ""},
    {"keeper possession spell length", "cycles"},
    {"keeper possession spells / s", "1/s"},
    {"time between releases", "cycles"},
    {"time to first release", "cycles"},
    {"ball-holder distance while a keeper holds", "m"},
    {"nearest taker to holder while a keeper holds", "m"},
    {"frames with a keeper holding", "frac"},
    {"frames with a taker within 1.085 m of ball", "frac"},
    {"taker-within-reach cycles / s", "1/s"},
    {"frames with the ball loose", "frac"},
    {"keeper spread (mean pairwise distance)", "m"},
    {"keeper distance to region border", "m"},
    {"keeper speed", "m/cycle"},
    {"taker speed", "m/cycle"},
    {"release aim error (to best-aligned teammate)", "deg"},
    {"releases with aim error > 10 deg", "frac"},
    {"angle pass line to nearest taker (completed)", "deg"},
    {"completed pass: receiver kicks it in its spell", "frac"},
    {"completed pass: cycles to receiver's first kick", "cycles"},
    {"end: keeper has ball", "frac"},
    {"end: taker has ball", "frac"},
    {"end: loose after keeper release", "frac"},
    {"end: loose after keeper touch, no release kick", "frac"},
    {"end: loose after taker touch", "frac"},
    {"end: loose, never touched", "frac"},
    {"loss rate: pass/clear: intercepted by taker", "1/s"},
    {"loss rate: pass/clear: untouched to the end", "1/s"},
    {"loss rate: while holding (holder had kicked)", "1/s"},
    {"loss rate: on reception (receiver never kicked)", "1/s"},
    {"loss rate: never held by a keeper", "1/s"},
    {"loss rate: out", "1/s"},
    {"loss rate: taken", "1/s"},
    {kDropBalls, ""},
};

class Table {
 public:
  Table() {
    for (const auto& [name, unit] : kStatistics) v_.push_back({name, unit, {}});
  }
  void add(const std::string& name, double num, double den) {
    for (StatisticValue& s : v_)
      if (s.name == name) return s.ratio.add(num, den);
    throw std::logic_error("episode_table: no statistic '" + name + "'");
  }
  std::vector<StatisticValue> take() { return std::move(v_); }

 private:
  std::vector<StatisticValue> v_;
};

struct Release {
  long step;     // the kick's step f; the ball is out of the kicker's reach in frame f
  int kicker;    // i
  int next;      // the next player within reach (the outcome), -1: the episode's end
  long touch;    // frame g of that touch, -1 for none
  double speed;  // m/cycle in the kick's step
};

struct Spell {
  int keeper;
  long first, last;  // frames
};

// What one episode's frames give every statistic: who is within reach of the ball, and
// who is nearest to it, in every frame (compare.py's `near` and `owner`).
class EpisodeView {
 public:
  explicit EpisodeView(const EpisodeFrames& e) : e_(e), frames_(e.cycles()) {
    const int players = e.keepers + e.takers;
    for (long k = 0; k < frames_; ++k) {
      std::set<int> in_reach;
      int best = -1;
      double best_d = kReach;
      for (int i = 0; i < players; ++i) {
        const double d = pos(k, i).dist(ball(k));
        if (d <= kReach) {
          in_reach.insert(i);
          if (d <= best_d) {
            best = i;
            best_d = d;
          }
        }
      }
      near_.push_back(std::move(in_reach));
      owner_.push_back(best);
    }
    find_releases();
    find_spells();
  }

  const EpisodeFrames& e() const { return e_; }
  long frames() const { return frames_; }
  Vec2 ball(long k) const { return e_.ball[static_cast<std::size_t>(k)]; }
  Vec2 pos(long k, int i) const {
    return e_.players[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
  }
  const std::set<int>& near(long k) const { return near_[static_cast<std::size_t>(k)]; }
  int owner(long k) const { return owner_[static_cast<std::size_t>(k)]; }
  bool keeper(int i) const { return i >= 0 && i < e_.keepers; }
  bool kicked(int i, long step) const {
    const auto& k = e_.kickers[static_cast<std::size_t>(step - 1)];
    return std::find(k.begin(), k.end(), i) != k.end();
  }
  const std::vector<Release>& releases() const { return releases_; }
  const std::vector<Spell>& spells() const { return spells_; }

 private:
  void find_releases() {
    for (long f = 1; f < frames_; ++f) {  // a kick in the last step shows no result
      for (int i : e_.kickers[static_cast<std::size_t>(f - 1)]) {
        if (!keeper(i) || pos(f, i).dist(ball(f)) <= kReach) continue;  // a hold kick
        Release r{f, i, -1, -1, ball(f).dist(ball(f - 1))};
        for (long h = f; h < frames_ && r.touch < 0; ++h) {
          double best_d = std::numeric_limits<double>::infinity();
          for (int j : near(h)) {
            if (j == i && h == f) continue;
            const double d = pos(h, j).dist(ball(h));
            if (d < best_d) {
              best_d = d;
              r.next = j;
              r.touch = h;
            }
          }
        }
        releases_.push_back(r);
      }
    }
  }

  void find_spells() {
    for (long k = 0; k < frames_;) {
      const int o = owner(k);
      if (!keeper(o)) {
        ++k;
        continue;
      }
      long j = k;
      while (j + 1 < frames_ && owner(j + 1) == o) ++j;
      spells_.push_back({o, k, j});
      k = j + 1;
    }
  }

  const EpisodeFrames& e_;
  const long frames_;
  std::vector<std::set<int>> near_;
  std::vector<int> owner_;
  std::vector<Release> releases_;
  std::vector<Spell> spells_;
};

// The angle (degrees, 0..180) at `from` between the ball's motion and the line to `p`.
double angle_off(Vec2 from, Vec2 motion, Vec2 p) {
  double d = std::abs(std::atan2(p.y - from.y, p.x - from.x) - std::atan2(motion.y, motion.x));
  d = std::fmod(d, 2.0 * std::numbers::pi);
  return std::min(d, 2.0 * std::numbers::pi - d) * 180.0 / std::numbers::pi;
}

void add_kicks_and_releases(const EpisodeView& v, double secs, Table& t) {
  const EpisodeFrames& e = v.e();
  double keeper_kicks = 0, taker_kicks = 0;
  for (const auto& step : e.kickers)
    for (int i : step) (v.keeper(i) ? keeper_kicks : taker_kicks) += 1;
  t.add("keeper kicks / s", keeper_kicks, secs);
  t.add("taker kicks / s", taker_kicks, secs);
  t.add("keeper kicks / episode", keeper_kicks, 1);
  const auto& rel = v.releases();
  const double n = static_cast<double>(rel.size());
  const auto count = [&](auto pred) {
    return static_cast<double>(std::count_if(rel.begin(), rel.end(), pred));
  };
  const auto completed = [&](const Release& r) { return v.keeper(r.next) && r.next != r.kicker; };
  const double passes = count(completed);
  t.add("releases / s", n, secs);
  t.add("completed passes / episode", passes, 1);
  t.add("completed passes / s", passes, secs);
  t.add("release outcome: keeper", passes, n);
  t.add("release outcome: taker", count([&](const Release& r) { return r.next >= e.keepers; }), n);
  t.add("release outcome: self", count([](const Release& r) { return r.next == r.kicker; }), n);
  t.add("release outcome: end", count([](const Release& r) { return r.next < 0; }), n);
  double slow = 0, slow_self = 0, slow_taker = 0, slow_wait = 0, slow_touched = 0;
  double fast = 0, fast_keeper = 0, fast_taker = 0, fast_end = 0;
  for (const Release& r : rel) {
    if (r.speed < kSlowRelease) {
      ++slow;
      slow_self += r.next == r.kicker;
      slow_taker += r.next >= e.keepers;
      if (r.touch >= 0) {
        slow_wait += static_cast<double>(r.touch - r.step);
        ++slow_touched;
      }
    } else if (r.speed >= kFastRelease) {
      ++fast;
      fast_keeper += v.keeper(r.next) && r.next != r.kicker;
      fast_taker += r.next >= e.keepers;
      fast_end += r.next < 0;
    }
  }
  t.add("slow releases (ball < 1 m/cycle) / s", slow, secs);
  t.add("slow release outcome: self", slow_self, slow);
  t.add("slow release outcome: taker", slow_taker, slow);
  t.add("slow release: cycles until next touch", slow_wait, slow_touched);
  t.add("fast release (>= 1.5 m/cycle) outcome: keeper", fast_keeper, fast);
  t.add("fast release (>= 1.5 m/cycle) outcome: taker", fast_taker, fast);
  t.add("fast release (>= 1.5 m/cycle) outcome: end", fast_end, fast);
}

void add_release_geometry(const EpisodeView& v, Table& t) {
  const EpisodeFrames& e = v.e();
  double flight = 0, speed = 0, speed_completed = 0, length = 0, taker1 = 0, taker2 = 0;
  double completed = 0, with_takers = 0;
  for (const Release& r : v.releases()) {
    speed += r.speed;
    std::vector<double> takers;
    for (int j = e.keepers; j < e.keepers + e.takers; ++j)
      takers.push_back(v.pos(r.step - 1, r.kicker).dist(v.pos(r.step - 1, j)));
    std::sort(takers.begin(), takers.end());
    if (!takers.empty()) {
      taker1 += takers[0];
      ++with_takers;
      if (takers.size() > 1) taker2 += takers[1];
    }
    if (v.keeper(r.next) && r.next != r.kicker) {
      flight += static_cast<double>(r.touch - r.step);
      length += v.ball(r.touch).dist(v.ball(r.step - 1));
      speed_completed += r.speed;
      ++completed;
    }
  }
  const double n = static_cast<double>(v.releases().size());
  t.add("pass flight time (completed)", flight, completed);
  t.add("ball speed after release kick", speed, n);
  t.add("ball speed after release kick (completed)", speed_completed, completed);
  t.add("pass length (completed)", length, completed);
  t.add("nearest taker to kicker at release", taker1, with_takers);
  t.add("2nd taker to kicker at release", taker2, e.takers > 1 ? with_takers : 0);
}

void add_spells(const EpisodeView& v, double secs, Table& t) {
  const auto& spells = v.spells();
  double cycles = 0;
  for (const Spell& s : spells) cycles += static_cast<double>(s.last - s.first + 1);
  // Kicks per release: the kicker's kicks from the start of its last spell that reaches
  // the frame before the release, up to the release.
  double kicks = 0;
  for (const Release& r : v.releases()) {
    long start = r.step - 1;
    for (const Spell& s : spells)
      if (s.keeper == r.kicker && s.first <= r.step - 1 && r.step - 1 <= s.last + 1)
        start = s.first;
    for (long st = start + 1; st <= r.step; ++st) kicks += v.kicked(r.kicker, st);
  }
  const double n = static_cast<double>(v.releases().size());
  t.add("kicks per release (same keeper spell)", kicks, n);
  t.add("keeper possession spell length", cycles, static_cast<double>(spells.size()));
  t.add("keeper possession spells / s", static_cast<double>(spells.size()), secs);
  double between = 0;
  for (std::size_t i = 1; i < v.releases().size(); ++i)
    between += static_cast<double>(v.releases()[i].step - v.releases()[i - 1].step);
  t.add("time between releases", between, std::max(n - 1.0, 0.0));
  if (!v.releases().empty())
    t.add("time to first release", static_cast<double>(v.releases().front().step), 1);
}

void add_frames(const EpisodeView& v, double secs, double half_length, double half_width,
                Table& t) {
  const EpisodeFrames& e = v.e();
  const int players = e.keepers + e.takers;
  double hold_d = 0, hold_t = 0, holding = 0, taker_near = 0, loose = 0;
  double spread = 0, border = 0, keeper_speed = 0, taker_speed = 0, steps = 0;
  for (long k = 0; k < v.frames(); ++k) {
    const int o = v.owner(k);
    if (v.keeper(o)) {
      ++holding;
      hold_d += v.pos(k, o).dist(v.ball(k));
      double nearest = std::numeric_limits<double>::infinity();
      for (int j = e.keepers; j < players; ++j)
        nearest = std::min(nearest, v.pos(k, o).dist(v.pos(k, j)));
      if (e.takers > 0) hold_t += nearest;
    }
    const std::set<int>& near = v.near(k);
    if (std::any_of(near.begin(), near.end(), [&](int j) { return j >= e.keepers; })) ++taker_near;
    if (near.empty()) ++loose;
    double pair_sum = 0, pairs = 0, edge = 0;
    for (int a = 0; a < e.keepers; ++a) {
      for (int c = a + 1; c < e.keepers; ++c) {
        pair_sum += v.pos(k, a).dist(v.pos(k, c));
        ++pairs;
      }
      edge += std::min(half_length - std::abs(v.pos(k, a).x), half_width - std::abs(v.pos(k, a).y));
    }
    spread += pair_sum / std::max(pairs, 1.0);
    border += edge / e.keepers;
    if (k + 1 < v.frames()) {
      double ks = 0, ts = 0;
      for (int j = 0; j < players; ++j)
        (v.keeper(j) ? ks : ts) += v.pos(k, j).dist(v.pos(k + 1, j));
      keeper_speed += ks / e.keepers;
      taker_speed += ts / std::max(e.takers, 1);
      ++steps;
    }
  }
  const double frames = static_cast<double>(v.frames());
  t.add("ball-holder distance while a keeper holds", hold_d, holding);
  t.add("nearest taker to holder while a keeper holds", hold_t, holding);
  t.add("frames with a keeper holding", holding, frames);
  t.add("frames with a taker within 1.085 m of ball", taker_near, frames);
  t.add("taker-within-reach cycles / s", taker_near, secs);
  t.add("frames with the ball loose", loose, frames);
  t.add("keeper spread (mean pairwise distance)", spread, frames);
  t.add("keeper distance to region border", border, frames);
  t.add("keeper speed", keeper_speed, steps);
  t.add("taker speed", taker_speed, steps);
}

// The server's drop balls (BallStuckRef): a frame in which the ball lies where it will lie
// the next frame too, with some player on the cleared circle around it (9.15 m + player
// size, to the logs' 1e-4 m rounding), and no player there the frame before. Reset frames
// are not drops: there the ball is placed and the players at their corners.
void add_drops(const EpisodeView& v, Table& t) {
  const EpisodeFrames& e = v.e();
  const int players = e.keepers + e.takers;
  constexpr double kCleared = 9.15 + 0.3, kTolerance = 1e-3;
  auto on_circle = [&](long k) {
    for (int j = 0; j < players; ++j)
      if (std::abs(v.pos(k, j).dist(v.ball(k)) - kCleared) < kTolerance) return true;
    return false;
  };
  double drops = 0;
  for (long k = 1; k + 1 < v.frames(); ++k)
    if (v.ball(k).dist(v.ball(k + 1)) < 1e-9 && on_circle(k) && !on_circle(k - 1)) ++drops;
  t.add(kDropBalls, drops, 1);
}

void add_aim(const EpisodeView& v, Table& t) {
  const EpisodeFrames& e = v.e();
  double aim = 0, aim10 = 0, aimed = 0, pass_angle = 0, pass_angles = 0;
  for (const Release& r : v.releases()) {
    const Vec2 b0 = v.ball(r.step - 1);
    const Vec2 motion = v.ball(r.step) - b0;
    if (motion.norm() < kAimMinSpeed) continue;
    double error = std::numeric_limits<double>::infinity();
    for (int j = 0; j < e.keepers; ++j)
      if (j != r.kicker) error = std::min(error, angle_off(b0, motion, v.pos(r.step - 1, j)));
    if (!std::isfinite(error)) continue;
    aim += error;
    aim10 += error > 10.0;
    ++aimed;
    if (!(v.keeper(r.next) && r.next != r.kicker) || e.takers == 0) continue;
    // Takers nearer the ball than the kicker is to the receiver (the first keeper but the
    // kicker within reach at the reception).
    double receiver_dist = std::numeric_limits<double>::infinity();
    for (int j : v.near(r.touch)) {
      if (v.keeper(j) && j != r.kicker) {
        receiver_dist = v.pos(r.step - 1, r.kicker).dist(v.pos(r.touch, j));
        break;
      }
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (int j = e.keepers; j < e.keepers + e.takers; ++j)
      if (b0.dist(v.pos(r.step - 1, j)) < receiver_dist)
        nearest = std::min(nearest, angle_off(b0, motion, v.pos(r.step - 1, j)));
    if (std::isfinite(nearest)) {
      pass_angle += nearest;
      ++pass_angles;
    }
  }
  t.add("release aim error (to best-aligned teammate)", aim, aimed);
  t.add("releases with aim error > 10 deg", aim10, aimed);
  t.add("angle pass line to nearest taker (completed)", pass_angle, pass_angles);
}

void add_receptions(const EpisodeView& v, Table& t) {
  double kicks_it = 0, receptions = 0, first_kick = 0, kicked_ones = 0;
  const long frames = v.frames();
  const long steps = static_cast<long>(v.e().kickers.size());
  for (const Release& r : v.releases()) {
    if (!(v.keeper(r.next) && r.next != r.kicker)) continue;
    int j = v.owner(r.touch);
    if (!v.keeper(j)) {
      double best = std::numeric_limits<double>::infinity();
      for (int c : v.near(r.touch)) {
        if (!v.keeper(c)) continue;
        const double d = v.pos(r.touch, c).dist(v.ball(r.touch));
        if (d < best) {
          best = d;
          j = c;
        }
      }
    }
    long h = r.touch;
    while (h + 1 < frames && v.near(h + 1).count(j)) ++h;
    long first = -1;
    for (long st = r.touch + 1; st <= std::min(h + 1, steps) && first < 0; ++st)
      if (v.kicked(j, st)) first = st;
    if (h + 1 >= frames && first < 0) continue;  // the episode ended at the receiver's feet
    ++receptions;
    if (first >= 0) {
      ++kicks_it;
      first_kick += static_cast<double>(first - r.touch);
      ++kicked_ones;
    }
  }
  t.add("completed pass: receiver kicks it in its spell", kicks_it, receptions);
  t.add("completed pass: cycles to receiver's first kick", first_kick, kicked_ones);
}

void add_ending(const EpisodeView& v, double secs, Table& t) {
  const EpisodeFrames& e = v.e();
  const long last = v.frames() - 1;
  long touched = -1;
  for (long k = 0; k <= last; ++k)
    if (!v.near(k).empty()) touched = k;
  std::string how;
  if (touched == last) {
    how = v.keeper(v.owner(last)) ? "keeper has ball" : "taker has ball";
  } else if (touched < 0) {
    how = "loose, never touched";
  } else if (!v.keeper(v.owner(touched))) {
    how = "loose after taker touch";
  } else {
    const int o = v.owner(touched);
    const bool released =
        std::any_of(v.releases().begin(), v.releases().end(),
                    [&](const Release& r) { return r.kicker == o && r.step >= touched; });
    how = released ? "loose after keeper release" : "loose after keeper touch, no release kick";
  }
  for (const char* name : {"keeper has ball", "taker has ball", "loose after keeper release",
                           "loose after keeper touch, no release kick", "loose after taker touch",
                           "loose, never touched"})
    t.add(std::string("end: ") + name, how == name ? 1 : 0, 1);
  // The phase the ball was lost in, from the last keeper spell.
  std::string phase = "never held by a keeper";
  if (!v.spells().empty()) {
    const Spell& s = v.spells().back();
    const bool released =
        std::any_of(v.releases().begin(), v.releases().end(), [&](const Release& r) {
          return r.kicker == s.keeper && s.first + 1 <= r.step && r.step <= s.last + 1;
        });
    bool kicked = false;
    for (long st = s.first + 1; st <= std::min(s.last + 1, static_cast<long>(e.kickers.size()));
         ++st)
      kicked = kicked || v.kicked(s.keeper, st);
    bool after_taker = false;
    for (long k = s.last + 1; k <= last; ++k)
      for (int j : v.near(k)) after_taker = after_taker || j >= e.keepers;
    if (released)
      phase = after_taker ? "pass/clear: intercepted by taker" : "pass/clear: untouched to the end";
    else
      phase = kicked ? "while holding (holder had kicked)" : "on reception (receiver never kicked)";
  }
  for (const char* name : {"pass/clear: intercepted by taker", "pass/clear: untouched to the end",
                           "while holding (holder had kicked)",
                           "on reception (receiver never kicked)", "never held by a keeper"})
    t.add(std::string("loss rate: ") + name, phase == name ? 1 : 0, secs);
  t.add("loss rate: out", e.out ? 1 : 0, secs);
  t.add("loss rate: taken", e.out ? 0 : 1, secs);
}

}  // namespace

bool is_ours_only(const std::string& name) { return name == kDropBalls; }

std::vector<StatisticValue> episode_statistics(const std::vector<EpisodeFrames>& episodes) {
  Table t;
  for (const EpisodeFrames& e : episodes) {
    if (e.cycles() < 2) continue;
    const double secs = static_cast<double>(e.cycles()) * kCycleS;
    const EpisodeView v(e);
    t.add("duration mean", secs, 1);
    t.add("out fraction", e.out ? 1 : 0, 1);
    add_kicks_and_releases(v, secs, t);
    add_release_geometry(v, t);
    add_spells(v, secs, t);
    add_frames(v, secs, 0.5 * e.length, 0.5 * e.width, t);
    add_aim(v, t);
    add_receptions(v, t);
    add_ending(v, secs, t);
    add_drops(v, t);
  }
  return t.take();
}

}  // namespace testbed::keepaway
