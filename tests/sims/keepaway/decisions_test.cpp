// Our skills against the keepaway framework's own decisions, one decision at a time: the
// framework's players, run on rcssserver with scripts/rcss-patches/keepaway-taker-log.patch
// and keepaway-keeper-log.patch, logged their beliefs and their command every cycle
// (tests/data/keepaway-rcss-decisions, its README says how). Each taker intercept is
// replayed through Skills::intercept on those beliefs; each keeper decision through the
// keeper's rules: which branch, then the state, the hand-coded action and the command.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/behaviours.hpp"
#include "sims/keepaway/params.hpp"
#include "sims/keepaway/perception.hpp"
#include "sims/keepaway/rcss_log.hpp"
#include "sims/keepaway/skills.hpp"
#include "sims/keepaway/state_vars.hpp"
#include "sims/keepaway/world.hpp"

namespace testbed::keepaway {
namespace {

namespace fs = std::filesystem;

struct Agreement {
  long decisions = 0, same_kind = 0;
  long dashes = 0, dashes_close = 0;  // power within 1
  long turns = 0, turns_close = 0;    // moment within 1 degree
};

Agreement replay_taker_intercepts(const fs::path& log) {
  const Params p;
  const Skills skills(p);
  std::map<int, SkillMemory> memory;  // per taker (unum)
  Agreement a;
  std::istringstream lines(rcss::read_log_text(log));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("TB ", 0) != 0) continue;
    std::istringstream s(line.substr(3));
    long cycle = 0;
    int unum = 0, type = 0;
    char branch = 0;
    double power, angle, x, y, vx, vy, body, bx, by, bvx, bvy, confidence;
    s >> cycle >> unum >> branch >> type >> power >> angle >> x >> y >> vx >> vy >> body >> bx >>
        by >> bvx >> bvy >> confidence;
    if (!s || cycle <= 0 || branch != 'I') continue;
    View v;
    v.self = p.keepers + unum - 1;
    v.now = cycle;
    v.pos = {x, y};
    v.vel = {vx, vy};
    v.body_deg = body;
    v.ball.pos = {bx, by};
    v.ball.vel = {bvx, bvy};
    v.ball.time = cycle;
    const Command c = skills.intercept(v, memory[unum]);
    ++a.decisions;
    // The framework's SoccerCommand types: 1 dash, 2 turn.
    if (type == 1 && c.kind == Command::Kind::dash) {
      ++a.same_kind;
      ++a.dashes;
      a.dashes_close += std::abs(c.power - power) < 1.0;
    } else if (type == 2 && c.kind == Command::Kind::turn) {
      ++a.same_kind;
      ++a.turns;
      a.turns_close += std::abs(c.moment - angle) < 1.0;
    }
  }
  return a;
}

TEST(KeepawayDecisions, TakersInterceptAsTheFrameworksDo) {
  const Agreement a = replay_taker_intercepts(fs::path(TESTBED_SOURCE_DIR) /
                                              "tests/data/keepaway-rcss-decisions/takers.tb.xz");
  ASSERT_GT(a.decisions, 4000);
  // On the whole 150-episode run the replay gives the framework's command in 99.79 % of
  // 36 290 intercepts, dash powers within 1 in 99.96 % and turn moments within 1 degree
  // in 99.88 % (this slice: 99.77, 99.97 and 99.92 %); what is left is not yet traced.
  // The bounds leave the slice's sampling room. The rules before issue 36 (the search
  // cut at the region's edge + 5 m, 30 cycles where nothing is reachable) fail them: on
  // this slice they give the same kind in 99.5 % and turns within 1 degree in 93 %.
  EXPECT_GT(static_cast<double>(a.same_kind) / a.decisions, 0.99);
  EXPECT_GT(static_cast<double>(a.dashes_close) / a.dashes, 0.995);
  EXPECT_GT(static_cast<double>(a.turns_close) / a.turns, 0.99);
}

// One KD or TD line (scripts/rcss-patches/keepaway-keeper-log.patch: a keeper's or a
// taker's decision and its beliefs), and for a keeper the KS and KP lines that follow it
// for the same cycle.
struct Decision {
  long cycle = 0;
  int unum = 0;
  char branch = 0;
  int type = 0, action = -1;
  double power = 0, angle = 0;
  View view;
  int state_count = -1;  // KS: keeperStateVars' count (0: not computable)
  std::vector<double> state;
  bool has_point = false;  // KP: the get-open point chosen
  Vec2 point;
};

// The framework's confidence is 1 - (cycles since seen) / 100; 0 when never seen.
long seen_at(double confidence, long now) {
  return confidence <= 0.0 ? -1000000 : now - std::lround(100.0 * (1.0 - confidence));
}

std::vector<Decision> read_decisions(const fs::path& log, const Params& p) {
  std::vector<Decision> out;
  std::map<std::pair<long, int>, Vec2> points;
  std::istringstream lines(rcss::read_log_text(log));
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream s(line.substr(std::min<std::size_t>(3, line.size())));
    const bool keeper = line.rfind("KD ", 0) == 0;
    if (keeper || line.rfind("TD ", 0) == 0) {
      // A taker's beliefs are in its own frame, which UvA turns half a circle for the team
      // on the right; its teammates are the takers, its opponents the keepers.
      const double sign = keeper ? 1.0 : -1.0;
      const double turn = keeper ? 0.0 : 180.0;
      Decision d;
      View& v = d.view;
      s >> d.cycle >> d.unum >> d.branch >> d.type >> d.power >> d.angle >> d.action >> v.pos.x >>
          v.pos.y >> v.vel.x >> v.vel.y >> v.body_deg;
      v.self = keeper ? d.unum - 1 : p.keepers + d.unum - 1;
      v.now = d.cycle;
      v.pos = v.pos * sign;
      v.vel = v.vel * sign;
      v.body_deg = norm_deg(v.body_deg + turn);
      for (int o = 0; o <= p.num_players(); ++o) {
        Belief b;
        double confidence = 0;
        long position_time = 0;
        s >> b.pos.x >> b.pos.y >> b.vel.x >> b.vel.y >> b.body_deg >> confidence >> b.seen_pos.x >>
            b.seen_pos.y >> b.seen_vel.x >> b.seen_vel.y >> b.motion_time >> position_time;
        b.pos = b.pos * sign;
        b.vel = b.vel * sign;
        b.seen_pos = b.seen_pos * sign;
        b.seen_vel = b.seen_vel * sign;
        b.body_deg = norm_deg(b.body_deg + turn);
        b.time = seen_at(confidence, d.cycle);
        const int mates = keeper ? p.keepers : p.takers;
        const int id = keeper ? o - 1 : o <= mates ? p.keepers + o - 1 : o - 1 - mates;
        (o == 0 ? v.ball : v.players[static_cast<std::size_t>(id)]) = b;
      }
      if (s && d.cycle > 0) out.push_back(d);
    } else if (line.rfind("KS ", 0) == 0 && !out.empty()) {
      long cycle = 0;
      int unum = 0, n = 0;
      s >> cycle >> unum >> n;
      Decision& d = out.back();
      if (cycle != d.cycle || unum != d.unum) continue;
      d.state.assign(static_cast<std::size_t>(std::max(n, 0)), 0.0);
      for (double& x : d.state) s >> x;
      d.state_count = n;
    } else if (line.rfind("KP ", 0) == 0) {
      long cycle = 0;
      int unum = 0;
      Vec2 point;
      s >> cycle >> unum >> point.x >> point.y;
      points[{cycle, unum}] = point;  // printed before its cycle's KD line
    }
  }
  for (Decision& d : out) {
    const auto it = points.find({d.cycle, d.unum});
    if (it != points.end()) d.has_point = true, d.point = it->second;
  }
  return out;
}

// Whether our command is the framework's: the same kind, and its values within 0.01
// (power, kick direction or turn moment; the log prints them to 17 digits).
bool same_command(const Decision& d, const Command& c) {
  constexpr double kTolerance = 0.01;
  switch (c.kind) {
    case Command::Kind::dash:
      return d.type == 1 && std::abs(c.power - d.power) < kTolerance;
    case Command::Kind::turn:
      return d.type == 2 && std::abs(c.moment - d.angle) < kTolerance;
    case Command::Kind::kick:
      return d.type == 6 && std::abs(c.power - d.power) < kTolerance &&
             std::abs(std::remainder(c.dir_deg - d.angle, 360.0)) < kTolerance;
    case Command::Kind::none:
      return d.type == 0;
  }
  return false;
}

struct KeeperAgreement {
  long decisions = 0, same_branch = 0;
  long with_ball = 0, same_state = 0, same_action = 0, same_with_ball_command = 0;
  long intercepts = 0, same_intercept = 0;
  long get_opens = 0, same_get_open = 0, points = 0, same_point = 0;
};

KeeperAgreement replay_keepers(const fs::path& log) {
  const Params p;
  const Behaviours rules(p);
  const Skills& skills = rules.skills();
  std::map<int, SkillMemory> memory;            // per keeper (unum)
  std::map<int, std::pair<long, int>> last_action;  // per keeper: cycle and action of its last
  KeeperAgreement a;
  for (const Decision& d : read_decisions(log, p)) {
    const View& v = d.view;
    const char ours = rules.ball_lost(v)                     ? 'L'
                      : skills.kickable(v)                   ? 'W'
                      : skills.fastest_teammate(v) == v.self ? 'F'
                                                             : 'S';
    ++a.decisions;
    // [FW] keeperWithBall: a pass begun last cycle goes on; the action is remembered only
    // when the state could be computed.
    const auto last = last_action.find(d.unum);
    const bool passing =
        last != last_action.end() && last->second.first == d.cycle - 1 && last->second.second > 0;
    const int passing_action = passing ? last->second.second : 0;
    if (d.branch == 'W' && d.state_count > 0) last_action[d.unum] = {d.cycle, d.action};
    if (ours != d.branch) continue;
    ++a.same_branch;
    if (d.branch == 'W') {
      ++a.with_ball;
      const int theirs = d.state_count > 0 ? d.action : 0;
      int action = 0;
      if (rules.state_computable(v)) {
        std::vector<double> state(static_cast<std::size_t>(p.num_state_vars()));
        keeper_state(v, p, state);
        bool same = d.state_count == p.num_state_vars();
        const std::size_t angles = state.size() - static_cast<std::size_t>(p.keepers - 1);
        for (std::size_t i = 0; same && i < state.size(); ++i) {
          const double theirs_i = i >= angles ? d.state[i] * kDegToRad : d.state[i];  // degrees
          same = std::abs(state[i] - theirs_i) < 1e-6;
        }
        a.same_state += same;
        Rng unused(1);
        action = passing ? passing_action : baseline_action(Baseline::hand_coded, state, p, unused);
      }
      a.same_action += action == theirs;
      a.same_with_ball_command += same_command(d, rules.keeper_with_ball(v, theirs));
    } else if (d.branch == 'F') {
      ++a.intercepts;
      a.same_intercept += same_command(d, skills.intercept(v, memory[d.unum]));
    } else if (d.branch == 'S') {
      ++a.get_opens;
      const Vec2 from = skills.ball_after(v, skills.cycles_to_ball(v, skills.fastest_teammate(v)));
      a.same_get_open += same_command(d, rules.get_open(v, from));
      if (d.has_point) {
        ++a.points;
        a.same_point += rules.get_open_point(v, from).dist(d.point) < 1e-3;  // KP: 4 decimals
      }
    }
  }
  return a;
}

double share(long part, long whole) {
  return static_cast<double>(part) / static_cast<double>(whole);
}

TEST(KeepawayDecisions, KeepersDecideAsTheFrameworksDo) {
  const KeeperAgreement a = replay_keepers(fs::path(TESTBED_SOURCE_DIR) /
                                           "tests/data/keepaway-rcss-decisions/keepers.kd.xz");
  ASSERT_GT(a.decisions, 4000);
  ASSERT_GT(a.with_ball, 500);
  // On the whole 300-episode run (98 429 keeper decisions; this slice's figures in
  // brackets): the same branch in 99.82 % (99.83 %); with the ball, the framework's state
  // within 1e-6 and its action in all 17 715 (779), its command in 99.61 % (99.49 %; the
  // rest are hold kicks within a few per cent of its power on cycles without a see);
  // intercepts 99.79 % (99.52 %); get-open commands 99.96 % (99.93 %) and points 99.95 %
  // (99.93 %). Before issue 36 ordered players at equal distances as the framework's
  // exchange sort does, the state differed in 1.0 % of with-ball decisions (the
  // symmetric start) and passes went to the other of two equidistant teammates. The bounds
  // leave the slice's sampling room.
  EXPECT_GT(share(a.same_branch, a.decisions), 0.995);
  EXPECT_GT(share(a.same_state, a.with_ball), 0.999);
  EXPECT_GT(share(a.same_action, a.with_ball), 0.999);
  EXPECT_GT(share(a.same_with_ball_command, a.with_ball), 0.99);
  EXPECT_GT(share(a.same_intercept, a.intercepts), 0.99);
  EXPECT_GT(share(a.same_get_open, a.get_opens), 0.995);
  EXPECT_GT(share(a.same_point, a.points), 0.995);
}

TEST(KeepawayDecisions, TakersDecideAsTheFrameworksDo) {
  // Every branch of [FW] KeepawayPlayer::taker() (H hold, T face a teammate's ball, I
  // intercept) on the first 40 episodes of a 300-episode Always Hold run, where takers
  // hold most often (README). On the whole run (18 048 taker decisions, 1 325 of them
  // holds) our Behaviours::taker gives the framework's command in 99.6 %, the holds in
  // 98.0 %; this slice 99.6 % and 98.4 % (184 of 187). Before issue 36 read holdBall's
  // "ball already in place" direction in the taker's own frame, 85.8 % of the run's holds
  // (86.6 % of the slice's) agreed.
  const Params p;
  const Behaviours rules(p);
  std::map<int, SkillMemory> memory;  // per taker
  long decisions = 0, same = 0, holds = 0, same_holds = 0;
  for (const Decision& d : read_decisions(
           fs::path(TESTBED_SOURCE_DIR) / "tests/data/keepaway-rcss-decisions/takers.td.xz", p)) {
    if (d.branch == 'S') continue;  // searching: the framework's first cycle only
    const bool agrees = same_command(d, rules.taker(d.view, memory[d.unum]));
    ++decisions;
    same += agrees;
    if (d.branch == 'H') {
      ++holds;
      same_holds += agrees;
    }
  }
  ASSERT_GT(decisions, 2000);
  ASSERT_GT(holds, 150);
  EXPECT_GT(share(same, decisions), 0.99);
  EXPECT_GT(share(same_holds, holds), 0.95);
}

// Where the server put the ball after a hold kick the framework's keeper chose on a cycle
// with a see, against our World from the server's state before it (the same slice's game
// log): the mean residual along the kick, and its standard error, with the command as
// the framework sent it (as_sent) or as it chose it.
struct KickResidual {
  double mean = 0, standard_error = 0;
  long kicks = 0;
};

KickResidual hold_kick_residual(const std::vector<Decision>& decisions, const rcss::GameLog& log,
                                bool truncated) {
  Params p;
  p.noise = NoiseParams::off();  // the server's noise is the residual's spread
  std::vector<double> along;
  for (const Decision& d : decisions) {
    if (d.branch != 'W' || d.type != 6 || d.action != 0 || d.view.ball.time != d.cycle) continue;
    const rcss::Show* now = log.at(d.cycle);
    const rcss::Show* next = log.at(d.cycle + 1);
    if (now == nullptr || next == nullptr) continue;
    World w(p);
    for (int i = 0; i < p.num_players(); ++i) {
      const rcss::LoggedPlayer& o = now->players[static_cast<std::size_t>(i)];
      w.set_player(i, {o.x, o.y}, {o.vx, o.vy}, o.body_deg);
    }
    w.place_ball({now->ball.x, now->ball.y}, {now->ball.vx, now->ball.vy});
    const Command chosen = Command::kick(d.power, d.angle);
    const Command c = truncated ? as_sent(chosen) : chosen;
    Rng unused(1);
    if (!w.kick(d.unum - 1, c.power, c.dir_deg, unused)) continue;
    w.step(unused);
    const Vec2 server{next->ball.x, next->ball.y};
    if (server.dist(w.ball().pos) > 1.0) continue;  // the next show is another episode's
    const Vec2 kick =
        Vec2::polar(1.0, now->players[static_cast<std::size_t>(d.unum - 1)].body_deg + c.dir_deg);
    const Vec2 r = server - w.ball().pos;
    along.push_back(r.x * kick.x + r.y * kick.y);
  }
  KickResidual k;
  k.kicks = static_cast<long>(along.size());
  for (double a : along) k.mean += a / static_cast<double>(k.kicks);
  double ss = 0;
  for (double a : along) ss += (a - k.mean) * (a - k.mean);
  k.standard_error =
      std::sqrt(ss / static_cast<double>(k.kicks - 1) / static_cast<double>(k.kicks));
  return k;
}

TEST(KeepawayDecisions, HoldKicksLandWhereTheServersDoWithTheCommandAsSent) {
  const fs::path data = fs::path(TESTBED_SOURCE_DIR) / "tests/data/keepaway-rcss-decisions";
  const Params p;
  const auto decisions = read_decisions(data / "keepers.kd.xz", p);
  const rcss::GameLog log = rcss::read_rcg(data / "keepers.rcg.xz", p.keepers, p.takers);
  const KickResidual sent = hold_kick_residual(decisions, log, true);
  const KickResidual chosen = hold_kick_residual(decisions, log, false);
  ASSERT_GT(sent.kicks, 200);
  // The server's ball minus ours along the kick, with the server's noise as the spread
  // (kick_rand, ball_rand): on the whole 300-episode run (6 923 such kicks) -0.10 cm with
  // the command as sent, -1.19 cm with the chosen one (the framework's (int) loses half
  // a unit of power on average, about 1.2 cm of ball travel); this slice's 299: -0.02 and
  // -1.09 cm, each +- 0.18 cm. Three standard errors
  // either way (a two-sided 0.3 % test) keeps sampling out of the verdict.
  EXPECT_LT(std::abs(sent.mean), 3.0 * sent.standard_error)
      << sent.mean << " +- " << sent.standard_error << " over " << sent.kicks;
  EXPECT_LT(chosen.mean, -3.0 * chosen.standard_error)
      << chosen.mean << " +- " << chosen.standard_error << " over " << chosen.kicks;
}

}  // namespace
}  // namespace testbed::keepaway
