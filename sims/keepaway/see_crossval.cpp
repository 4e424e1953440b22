#include "sims/keepaway/see_crossval.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "sims/keepaway/perception.hpp"

namespace testbed::keepaway {

namespace {

constexpr std::size_t kExamples = 20;

// How far the game log's rounding can move what the model computes: each coordinate of a
// place to 1e-4 m (so a relative position by up to 2 * 0.5e-4 * sqrt 2), the body and the
// neck to 1e-3 degree each. A full-precision log leaves only double rounding.
struct Margins {
  double pos = 0, angle = 0;
};
Margins margins(const rcss::GameLog& game) {
  if (game.full_precision) return {1e-9, 1e-9};
  return {2.0 * 0.5e-4 * std::sqrt(2.0), 2.0 * 0.5e-3};
}

// What the model sends of one object, with the spread the log's rounding allows.
struct Expected {
  bool ball = false;
  int team = 0, unum = 0;  // players
  std::set<Sight> sights;  // the kinds it may be sent as
  double dist_lo = 0, dist_hi = 0;
  double dir_lo = 0, dir_hi = 0;  // whole degrees; dir_lo may be -180 and dir_hi 180 apart
  bool matched = false;
};

Expected expect(const VisionParams& vision, const rcss::LoggedPlayer& me, double x, double y,
                Margins m) {
  Expected e;
  const Vec2 rel{x - me.x, y - me.y};
  const double d = rel.norm();
  const Vec2 head = Vec2::polar(1.0, me.body_deg + me.neck_deg);
  const double dir = direction_from_head(head, rel);
  const double dir_margin = (d > m.pos ? std::asin(m.pos / d) * kRadToDeg : 180.0) + m.angle;
  for (double dd : {-dir_margin, 0.0, dir_margin})
    for (double dr : {-m.pos, 0.0, m.pos}) e.sights.insert(sight(vision, norm_deg(dir + dd), d + dr));
  e.dist_lo = quantise_distance(std::max(0.0, d - m.pos));
  e.dist_hi = quantise_distance(d + m.pos);
  e.dir_lo = std::rint(dir - dir_margin);
  e.dir_hi = std::rint(dir + dir_margin);
  return e;
}

bool direction_fits(const Expected& e, double dir) {
  // Directions wrap at +-180: try the sent one and its turn either way.
  for (double d : {dir, dir - 360.0, dir + 360.0})
    if (d >= e.dir_lo - 1e-9 && d <= e.dir_hi + 1e-9) return true;
  return false;
}

bool distance_fits(const Expected& e, double dist) {
  return dist >= e.dist_lo - 1e-6 && dist <= e.dist_hi + 1e-6;
}

Sight sent_as(const rcss::LoggedSeenObject& o) { return o.close ? Sight::close : Sight::full; }

std::string describe(const rcss::LoggedSee& s, const std::string& what) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "cycle %ld, %s %d: ", s.time, s.keeper ? "keeper" : "taker",
                s.unum);
  return buf + what;
}

std::string object_name(const Expected& e) {
  if (e.ball) return "the ball";
  return std::string(e.team == 0 ? "keeper " : "taker ") + std::to_string(e.unum);
}

class Checker {
 public:
  Checker(const rcss::GameLog& game, const VisionParams& vision, SeeCheck& out)
      : game_(game), vision_(vision), m_(margins(game)), out_(out) {}

  void check(const rcss::LoggedSee& s) {
    if (s.time <= 0) {  // before kick-off the server's clock stands at 0 for many shows
      ++out_.before_play;
      return;
    }
    const rcss::Show* show = game_.at(s.time);
    const int self = rcss::player_index(s.keeper ? 'l' : 'r', s.unum, game_.keepers, game_.takers);
    if (show == nullptr || self < 0) {
      ++out_.without_show;
      return;
    }
    ++out_.messages;
    const rcss::LoggedPlayer& me = show->players[static_cast<std::size_t>(self)];
    std::vector<Expected> expected;
    Expected ball = expect(vision_, me, show->ball.x, show->ball.y, m_);
    ball.ball = true;
    expected.push_back(ball);
    for (int i = 0; i < static_cast<int>(show->players.size()); ++i) {
      if (i == self) continue;
      const rcss::LoggedPlayer& p = show->players[static_cast<std::size_t>(i)];
      Expected e = expect(vision_, me, p.x, p.y, m_);
      e.team = i < game_.keepers ? 0 : 1;
      e.unum = i < game_.keepers ? i + 1 : i - game_.keepers + 1;
      expected.push_back(e);
    }
    // Identified objects first (the ball, numbered players), then the anonymous ones,
    // each to the first unmatched player its kind, team and values fit.
    std::vector<const rcss::LoggedSeenObject*> anonymous;
    for (const rcss::LoggedSeenObject& o : s.objects) {
      if (!o.ball && (o.close || o.unum == 0)) {
        anonymous.push_back(&o);
        continue;
      }
      Expected* e = nullptr;
      for (Expected& c : expected)
        if (o.ball ? c.ball : (!c.ball && c.team == o.team && c.unum == o.unum)) e = &c;
      if (e == nullptr || e->matched) {
        violation(out_.set_violations, s, "an object sent twice or not in the game");
        continue;
      }
      judge(s, *e, o);
    }
    for (const rcss::LoggedSeenObject* o : anonymous) {
      if (!o->close && o->has_dist && o->dist <= kUnumFarLength)
        violation(out_.anonymous_near, s, "a player sent without its number within 20 m");
      Expected* fit = nullptr;
      for (Expected& c : expected) {
        if (c.ball || c.matched || !c.sights.count(sent_as(*o))) continue;
        if (o->team >= 0 && c.team != o->team) continue;
        if (direction_fits(c, o->dir_deg) && (!o->has_dist || distance_fits(c, o->dist))) {
          fit = &c;
          break;
        }
      }
      if (fit == nullptr) {
        violation(out_.set_violations, s, "an anonymous player no player of the log fits");
        continue;
      }
      judge(s, *fit, *o);
    }
    for (const Expected& e : expected) {
      if (e.matched) continue;
      if (e.sights.count(Sight::unseen) == 0) {
        ++out_.objects;
        violation(out_.set_violations, s, object_name(e) + " in view but not sent");
      } else if (e.sights.size() > 1) {
        ++out_.objects;
        ++out_.ambiguous;
      }
    }
  }

 private:
  void judge(const rcss::LoggedSee& s, Expected& e, const rcss::LoggedSeenObject& o) {
    e.matched = true;
    ++out_.objects;
    if (!e.sights.count(sent_as(o))) {
      violation(out_.set_violations, s,
                object_name(e) + (o.close ? " sent as close" : " sent in the cone") +
                    ", which the model does not");
      return;
    }
    if (e.sights.size() > 1) ++out_.ambiguous;
    judge_value(out_.directions, out_.direction_violations, direction_fits(e, o.dir_deg), s, e,
                "direction", o.dir_deg, e.dir_lo, e.dir_hi);
    if (o.has_dist)
      judge_value(out_.distances, out_.distance_violations, distance_fits(e, o.dist), s, e,
                  "distance", o.dist, e.dist_lo, e.dist_hi);
  }

  // One sent value against the model's range.
  void judge_value(long& count, long& violations, bool fits, const rcss::LoggedSee& s,
                   const Expected& e, const char* what, double sent, double lo, double hi) {
    ++count;
    if (fits) return;
    char buf[120];
    std::snprintf(buf, sizeof buf, ": %s %g, the model %g..%g", what, sent, lo, hi);
    violation(violations, s, object_name(e) + buf);
  }

  void violation(long& count, const rcss::LoggedSee& s, const std::string& what) {
    ++count;
    if (out_.examples.size() < kExamples) out_.examples.push_back(describe(s, what));
  }

  const rcss::GameLog& game_;
  const VisionParams& vision_;
  Margins m_;
  SeeCheck& out_;
};

// Each receiver's sees: on exactly two cycles of three, the same two from its first see to
// its last (the counts of the third, and of cycles missing one of the two, are violations).
void check_timing(const std::vector<rcss::LoggedSee>& sees, const VisionParams& vision,
                  SeeCheck& out) {
  std::map<std::pair<bool, int>, std::vector<long>> by_receiver;
  for (const rcss::LoggedSee& s : sees)
    if (s.time > 0) by_receiver[{s.keeper, s.unum}].push_back(s.time);
  // Sees a window of three cycles (eight visual ticks) holds at this interval.
  const int per_window = 8 / vision.see_interval_ticks();
  for (auto& [who, times] : by_receiver) {
    if (times.empty()) continue;
    ++out.receivers;
    std::sort(times.begin(), times.end());
    std::array<long, 3> residues{};
    for (long t : times) ++residues[static_cast<std::size_t>(t % 3)];
    if (per_window != 2) continue;  // only normal width is logged (no change_view)
    // The two residues it sees on: the two most frequent.
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return residues[static_cast<std::size_t>(a)] > residues[static_cast<std::size_t>(b)];
    });
    const int off = order[2];
    long expected = 0;
    for (long t = times.front(); t <= times.back(); ++t) expected += (t % 3) != off;
    const long on = static_cast<long>(times.size()) - residues[static_cast<std::size_t>(off)];
    // Repeats of a cycle count as extra, gaps as missing.
    std::set<long> distinct(times.begin(), times.end());
    const long repeats = static_cast<long>(times.size() - distinct.size());
    const long wrong =
        residues[static_cast<std::size_t>(off)] + repeats + std::max(0L, expected - (on - repeats));
    out.timing_violations += wrong;
    if (wrong > 0 && out.examples.size() < kExamples) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "%s %d: sees on cycles mod 3 = 0/1/2: %ld/%ld/%ld over %ld..%ld",
                    who.first ? "keeper" : "taker", who.second, residues[0], residues[1],
                    residues[2], times.front(), times.back());
      out.examples.push_back(buf);
    }
  }
}

}  // namespace

SeeCheck check_sees(const rcss::GameLog& game, const std::vector<rcss::LoggedSee>& sees,
                    const VisionParams& vision) {
  SeeCheck out;
  Checker checker(game, vision, out);
  for (const rcss::LoggedSee& s : sees) checker.check(s);
  check_timing(sees, vision, out);
  return out;
}

}  // namespace testbed::keepaway
