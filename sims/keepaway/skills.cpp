#include "sims/keepaway/skills.hpp"

#include <algorithm>
#include <cmath>

namespace testbed::keepaway {

namespace {
// A player counts as arrived a little inside the kickable distance, so it can kick.
constexpr double kReachSlack = 0.1;
}  // namespace

Skills::Skills(const Params& params) : params_(params) {
  const ServerParams& s = params.server;
  double vel = 0.0, covered = 0.0;
  for (std::size_t n = 1; n < run_distance_.size(); ++n) {
    vel = std::min(vel + dash_acceleration(s, s.max_power), s.player_speed_max);
    covered += vel;
    vel *= s.player_decay;
    run_distance_[n] = covered;
  }
  const double reach = s.kickable_distance() - kReachSlack;
  for (std::size_t n = 0; n < reach_run2_.size(); ++n)
    reach_run2_[n] = (run_distance_[n] + reach) * (run_distance_[n] + reach);
  // Powers of the decays as tables: std::pow in the prediction loops cost more than all
  // the rest of a cycle's behaviours.
  double pp = 1.0, pb = 1.0;
  for (std::size_t n = 0; n < player_roll_.size(); ++n) {
    player_roll_[n] = (1.0 - pp) / (1.0 - s.player_decay);
    ball_roll_[n] = (1.0 - pb) / (1.0 - s.ball_decay);
    pp *= s.player_decay;
    pb *= s.ball_decay;
  }
  for (std::size_t n = 1; n < rolls_sum_.size(); ++n)
    rolls_sum_[n] = rolls_sum_[n - 1] + player_roll_[n];
}

bool Skills::is_opponent(const View& v, int id) const { return params_.opponents(v.self, id); }

Vec2 Skills::opponent_goal(const View& v) const {
  constexpr double kHalfPitch = 52.5;  // [RS] pitch_length 105
  return Vec2{v.self < params_.keepers ? kHalfPitch : -kHalfPitch, 0.0};
}

Vec2 Skills::forward(const View& v) const {
  return Vec2{v.self < params_.keepers ? 1.0 : -1.0, 0.0};
}

bool Skills::kickable(const View& v) const {
  return v.pos.dist(v.ball.pos) <= params_.server.kickable_distance();
}

Vec2 Skills::ball_after(const View& v, int n) const {
  // Closed form of n cycles of x += v; v *= decay.
  if (n < static_cast<int>(ball_roll_.size()))
    return v.ball.pos + v.ball.vel * ball_roll_[static_cast<std::size_t>(n)];
  const double decay = params_.server.ball_decay;
  return v.ball.pos + v.ball.vel * ((1.0 - std::pow(decay, n)) / (1.0 - decay));
}

namespace {
// What running-time predictions need of one player, computed once per prediction.
struct Runner {
  Vec2 from;  // where its velocity takes it next cycle
  Vec2 body;  // unit vector of its body direction
};
}  // namespace

static int cycles_for(const Runner& r, Vec2 target, const std::array<double, 64>& reach_run2) {
  // reach_run2[n]: (metres run in n cycles + reach)^2, so no square root is needed.
  const Vec2 to = target - r.from;
  const double len2 = to.norm2();
  if (len2 <= reach_run2[0]) return 0;
  // More than 7 degrees off the body direction costs a turn (a dot-product test).
  static const double cos2_turn = std::pow(std::cos(kWhenToTurnDeg * kDegToRad), 2);
  const double along = to.dot(r.body);
  const int turn = along < 0.0 || along * along < cos2_turn * len2 ? 1 : 0;
  const auto it = std::lower_bound(reach_run2.begin() + 1, reach_run2.end(), len2);
  const int run = it == reach_run2.end() ? static_cast<int>(reach_run2.size())
                                         : static_cast<int>(it - reach_run2.begin());
  return turn + run;
}

double Skills::reach_bound(int n, double excess) const {
  // A dash changes the velocity by at most dash_acceleration(max_power) and the speed
  // limit only takes away (a projection onto a disc), so n commands can move a player at
  // most (that + excess) * sum_{j <= n} roll(j) from where it would roll without them;
  // within reach of the ball means within max_kick of that. Squared.
  const ServerParams& s = params_.server;
  const double r = s.kickable_distance() +
                   (dash_acceleration(s, s.max_power) + excess) *
                       rolls_sum_[static_cast<std::size_t>(std::min(n, 63))] +
                   1e-9;
  return r * r;
}

Skills::Interception Skills::fastest_to_ball(const View& v, int first, int last) const {
  Interception best;
  std::array<Runner, kMaxPlayers> runners;
  for (int id = first; id < last; ++id) {
    const Belief& p = v.players[static_cast<std::size_t>(id)];
    runners[static_cast<std::size_t>(id)] = Runner{p.pos + p.vel, Vec2::polar(1.0, p.body_deg)};
  }
  const double decay = params_.server.ball_decay;
  Vec2 ball = v.ball.pos, vel = v.ball.vel;
  for (int n = 0; n <= kPredictionCycles; ++n) {
    for (int id = first; id < last; ++id) {
      if (cycles_for(runners[static_cast<std::size_t>(id)], ball, reach_run2_) <= n) {
        best.player = id;
        best.cycles = n;
        best.point = ball;
        return best;
      }
    }
    ball += vel;
    vel *= decay;
  }
  // Nobody within the horizon: the one nearest to where the ball will be.
  double nearest = 1e300;
  for (int id = first; id < last; ++id) {
    const double d = v.players[static_cast<std::size_t>(id)].pos.dist(ball);
    if (d < nearest) {
      nearest = d;
      best.player = id;
    }
  }
  best.point = ball;
  return best;
}

int Skills::fastest_teammate(const View& v) const {
  const double speed = params_.server.player_speed_max;
  const auto usable = [&](int id) {
    return id == v.self ||
           v.confidence(v.players[static_cast<std::size_t>(id)]) >= kPlayerConfidenceThreshold;
  };
  const auto where = [&](int id) {
    return id == v.self ? v.pos : v.players[static_cast<std::size_t>(id)].pos;
  };
  int fastest = -1;
  for (int n = 0; n <= kPredictionCycles; ++n) {
    const Vec2 point = ball_after(v, n);
    int team = 100, opponents = 100;
    fastest = -1;
    for (int id = 0; id < params_.num_players(); ++id) {
      if (!usable(id) || where(id).dist(point) / speed >= n + 1) continue;
      const int c = cycles_to_point(v, id, point);
      if (is_opponent(v, id)) {
        opponents = std::min(opponents, c);
      } else if (c < team) {
        team = c;
        fastest = id;
      }
    }
    if (team <= n) return fastest;
    if (opponents <= n) {
      // An opponent is there first: the teammate fastest to where it intercepts.
      int best = 100;
      fastest = -1;
      for (int id = 0; id < params_.num_players(); ++id) {
        if (is_opponent(v, id) || !usable(id) || where(id).dist(point) / speed >= best) continue;
        const int c = cycles_to_point(v, id, point);
        if (c < best) {
          best = c;
          fastest = id;
        }
      }
      return fastest;
    }
  }
  return fastest;  // the last cycle's lowest count, if anyone's passed the reach test
}

int Skills::cycles_to_ball(const View& v, int id) const {
  if (id < 0) return 101;
  const Belief& b = v.players[static_cast<std::size_t>(id)];
  if (b.pos.dist(v.ball.pos) > 40.0) return 101;
  if (v.ball.vel.norm() < 0.01) return cycles_to_point(v, id, v.ball.pos);
  constexpr double kUnknown = -1000.0;  // [UvA] UnknownDoubleValue: no previous point
  int n = 0, to_ball = 100;
  Vec2 point{0.0, 0.0}, previous{kUnknown, kUnknown};
  while (n <= to_ball && n < kPredictionCycles && point.dist(previous) > 1e-4) {
    ++n;
    previous = point;
    point = ball_after(v, n);
    if (b.pos.dist(point) / params_.server.player_speed_max < n + 1)
      to_ball = cycles_to_point(v, id, point);
  }
  return to_ball;
}

int Skills::cycles_to_point(const View& v, int id, Vec2 target) const {
  const double reach = params_.server.kickable_distance();
  if (id == v.self) {
    // Our own state is known: simulate moveToPos's commands until within reach.
    if (target.dist(v.pos) < reach) return 0;
    BodyState s{v.pos, v.vel, v.body_deg};
    int cycles = 0;
    constexpr int kGiveUp = 200;  // not the framework's (it has no limit): a guard
    while (s.pos.dist(target) > reach && cycles < kGiveUp) {
      predict_move(s, move_to_in(s, target, 1, 2.5));
      ++cycles;
    }
    return cycles;
  }
  const Belief& b = v.players[static_cast<std::size_t>(id)];
  if (target.dist(b.seen_pos) < reach) return 0;
  const double desired = (target - b.seen_pos).dir_deg();
  // Counted from the see the position comes from (so negative at first). Motion seen more
  // than 3 cycles ago is too old: the player is taken to face the point at 0.3 m/cycle.
  int cycles = static_cast<int>(b.motion_time - v.now);
  BodyState s{b.seen_pos, b.seen_vel, b.body_deg};
  if (cycles < -3) {
    s = BodyState{b.seen_pos, Vec2::polar(0.3, desired), desired};
    cycles = is_opponent(v, id) ? -2 : 0;  // [UvA]: "otherwise too optimistic"
  }
  if (b.time > b.motion_time) cycles = std::max(cycles, static_cast<int>(b.time - v.now));
  // Sometimes it dashes to stand still and turns then.
  Command c = move_to_in(s, target, 1, 2.5);
  const auto off = [&] { return std::abs(norm_deg(s.body_deg - desired)); };
  while (c.kind == Command::Kind::turn ||
         (off() > 20.0 && c.kind == Command::Kind::dash && c.power < 0.0)) {
    ++cycles;
    predict_move(s, c);
    if (target.dist(s.pos) < reach) return cycles;
    c = move_to_in(s, target, 1, 2.5);
  }
  return cycles + cycles_for_distance(s.pos.dist(target), s.vel.dot(s.body));
}

int Skills::cycles_for_distance(double dist, double speed) const {
  const ServerParams& s = params_.server;
  const double reach = s.kickable_distance();
  double previous = -1.0;
  int n = 0;
  while (dist > reach && (std::abs(speed - previous) > 1e-4 || speed < 0.3) && n < 40) {
    previous = speed;
    speed = std::min(speed + s.max_power * s.dash_power_rate, s.player_speed_max);
    dist = std::max(0.0, dist - speed);
    speed *= s.player_decay;
    ++n;
  }
  speed /= s.player_decay;
  if (dist > reach) n += static_cast<int>(std::ceil((dist - reach) / speed));
  return std::max(0, n);
}

Command Skills::turn_body(double body_deg, Vec2 vel, double abs_deg) const {
  // The server divides the moment by (1 + inertia_moment * speed); ask for that much more.
  const ServerParams& s = params_.server;
  const double moment = norm_deg(abs_deg - body_deg) * (1.0 + s.inertia_moment * vel.norm());
  return Command::turn(std::clamp(moment, s.min_moment, s.max_moment));
}

Command Skills::turn_to_angle(const View& v, double abs_deg) const {
  return turn_body(v.body_deg, v.vel, abs_deg);
}

Command Skills::turn_to_point(const View& v, Vec2 p) const {
  return turn_to_angle(v, (p - (v.pos + v.vel)).dir_deg());
}

Command Skills::move_to(const View& v, Vec2 target) const {
  // [UvA] moveToPos(target, when-to-turn angle) with no backward dashing: dash when the
  // target lies within 7 degrees of the body direction, seen from where the player rolls
  // out to; else directTowards.
  const ServerParams& s = params_.server;
  const BodyState me{v.pos, v.vel, v.body_deg};
  const double to_deg = (target - (v.pos + v.vel * (1.0 / (1.0 - s.player_decay)))).dir_deg();
  if (std::abs(norm_deg(to_deg - v.body_deg)) < kWhenToTurnDeg)
    return Command::dash(power_for_dash(me, target, 1));
  // [UvA] directTowards: count the turns it takes to face the target; one or two: turn
  // (aiming from where the player will be in two cycles); more: stop first.
  BodyState b = me;
  int turns = 0;
  while (std::abs(norm_deg(to_deg - b.body_deg)) > kWhenToTurnDeg && turns < 5) {
    ++turns;
    predict_move(b, turn_body(b.body_deg, b.vel, to_deg));
  }
  if (turns <= 2)
    return turn_body(v.body_deg, v.vel, (target - (v.pos + v.vel * player_roll(2))).dir_deg());
  return Command::dash(power_for_dash(me, v.pos, 1));
}

double Skills::power_for_dash(const BodyState& b, Vec2 target, int cycles) const {
  // [UvA] getPowerForDash: the first speed that covers the distance along the body in
  // `cycles` cycles, d (1 - decay) / (1 - decay^cycles) = d / roll(cycles), capped, less
  // the current speed along the body.
  const ServerParams& s = params_.server;
  const double along = (target - b.pos).dot(b.body);
  const double first = std::min(along / player_roll(cycles), s.player_speed_max);
  const double power = (first - b.vel.dot(b.body)) / (s.dash_power_rate * s.effort);
  return std::clamp(power, s.min_power, s.max_power);
}

std::optional<Command> Skills::collide_with_ball(const View& v) const {
  // [UvA] collideWithBall: running into the ball stops both (the server's collision
  // rule), after which the player can turn at once; try a turn, then one dash.
  const ServerParams& s = params_.server;
  if (v.pos.dist(v.ball.pos) > v.ball.vel.norm() + s.player_speed_max) return std::nullopt;
  const Vec2 ball1 = ball_after(v, 1);
  const double touch = s.ball_size + s.player_size;
  const BodyState me{v.pos, v.vel, v.body_deg};
  for (const Command c :
       {turn_to_point(v, v.pos + forward(v)), Command::dash(power_for_dash(me, ball1, 1))}) {
    BodyState after = me;
    predict_move(after, c);
    if (after.pos.dist(ball1) < touch) return c;
  }
  return std::nullopt;
}

std::optional<Command> Skills::one_dash_intercept(const View& v) const {
  // [UvA] interceptClose's "dash 1x": the points where the body line (from where the
  // player rolls to next cycle) crosses a circle of radius player + ball +
  // kickable_margin / 6 round the ball's next position, the one farther up the x axis
  // first ("move as much forward as possible"); the framework predicts these dashes with
  // the power cut to an integer.
  const ServerParams& s = params_.server;
  const BodyState me{v.pos, v.vel, v.body_deg};
  const Vec2 ball1 = ball_after(v, 1);
  const auto reaches = [&](double power) {
    BodyState after = me;
    predict_move(after, Command::dash(power));
    return after.pos.dist(ball1) < 0.95 * s.kickable_distance();
  };
  const Vec2 from = v.pos + v.vel;
  const Vec2 rel = from - ball1;
  const double radius = s.player_size + s.ball_size + s.kickable_margin / 6.0;
  const double half_b = me.body.dot(rel);
  const double disc = half_b * half_b - (rel.dot(rel) - radius * radius);
  if (disc >= 0.0) {
    const double root = std::sqrt(disc);
    Vec2 first = from + me.body * (-half_b + root), second = from + me.body * (-half_b - root);
    // "Farther up the x axis" in the player's own frame (ties: up its y axis).
    const Vec2 up = forward(v);
    const double gain_x = (second.x - first.x) * up.x, gain_y = (second.y - first.y) * up.x;
    if (gain_x > 0.0 || (gain_x == 0.0 && gain_y > 0.0)) std::swap(first, second);
    for (const Vec2 point : {first, second}) {
      const double power = power_for_dash(me, point, 1);
      if (reaches(std::trunc(power))) return Command::dash(power);
    }
  }
  // "dash 1x possible (special)": straight for the ball, for when the circle lies off
  // the body line.
  const double power = power_for_dash(me, ball1, 1);
  if (reaches(power)) return Command::dash(power);
  return std::nullopt;
}

std::optional<Command> Skills::intercept_close(const View& v) const {
  // [UvA] interceptClose: a command that brings the ball within reach in one or two
  // cycles, preferring to end up facing the desired heading (0 degrees in its own frame; the
  // opponents' goal when far up the pitch) unless an opponent is within 3 m.
  const ServerParams& s = params_.server;
  const double max_kick = s.kickable_distance();
  // "bReady": beyond this distance the framework returns no command (the branches it
  // still tries then all need the ball within a few metres next cycle).
  if (v.pos.dist(v.ball.pos) >
      3.0 * s.player_speed_max + (1.0 + s.ball_decay) * s.ball_speed_max + max_kick)
    return std::nullopt;
  constexpr double kAngleThreshold = 25.0;
  // Both tests in the player's own frame (see forward()): heading 0 there, and "far up
  // the pitch" measured along its own x axis.
  const Vec2 up = forward(v);
  const double desired =
      v.pos.x * up.x > kPenaltyX - 5.0 ? (opponent_goal(v) - v.pos).dir_deg() : up.dir_deg();
  const std::optional<Command> dash = one_dash_intercept(v);
  if (dash && nearest_opponent(v, v.pos, params_).dist < 3.0) return dash;

  // A turn towards the desired heading, and a second one: acceptable if the ball stays
  // well within reach, taken at once if the heading is then within 25 degrees of it.
  std::optional<Command> turn;
  const Command first = turn_to_angle(v, desired);
  BodyState after{v.pos, v.vel, v.body_deg};
  const auto turn_ends_facing = [&](int cycles) {
    if (after.pos.dist(ball_after(v, cycles)) >= 0.8 * max_kick) return false;
    turn = first;
    return std::abs(norm_deg(desired - after.body_deg)) < kAngleThreshold;
  };
  predict_move(after, first);
  if (turn_ends_facing(1)) return first;
  predict_move(after, turn_body(after.body_deg, after.vel, desired));
  if (turn_ends_facing(2)) return first;

  if (std::abs(norm_deg(desired - v.body_deg)) > kAngleThreshold) {
    if (const std::optional<Command> collide = collide_with_ball(v)) return collide;
    // Stop, to turn next cycle. The framework compares where the player is after one
    // cycle with where the ball is after two; kept as it is.
    BodyState stopped{v.pos, v.vel, v.body_deg};
    const Command stop = Command::dash(power_for_dash(stopped, v.pos, 1));
    predict_move(stopped, stop);
    if (stopped.pos.dist(ball_after(v, 2)) < 0.8 * max_kick) return stop;
  }
  if (turn) return turn;
  return dash;
}

namespace {
// [UvA] WorldModel::isInField: the interception search follows the ball over the whole
// pitch, not the keepaway region; and its "safer point" only within 50 x 32 m of the
// centre (predictCommandToInterceptBall).
constexpr double kPitchHalfLength = 52.5, kPitchHalfWidth = 34.0;
constexpr double kSaferHalfLength = 50.0, kSaferHalfWidth = 32.0;
// Where nothing is reachable, [UvA] heads for the ball's place after iFirstBall = 100
// cycles (its initial value), i.e. where the ball comes to rest.
constexpr int kNoInterception = 100;
}  // namespace

Command Skills::intercept(const View& v, SkillMemory& memory) const {
  // [FW] BasicPlayer::intercept: the close intercept when it applies within two cycles,
  // else WorldModel::predictCommandToInterceptBall: for each point of the ball's path
  // (up to 30 cycles, and 20 past the first reachable one) simulate moving there; take the
  // first reachable point, or a safer or the remembered one close to it. Checked decision
  // by decision against the framework's takers (issue 36, KeepawayDecisions: their logged
  // beliefs replayed through this function give their command in 99.8 % of 36 290).
  const ServerParams& s = params_.server;
  const double max_kick = s.kickable_distance();
  if (v.now - memory.time > 2) memory.point = Vec2{1e9, 1e9};
  memory.time = v.now;
  const BodyState me{v.pos, v.vel, v.body_deg};
  // Over the speed limit (noise can put us there) a dash may also lose what the limit cuts.
  const double excess = std::max(0.0, v.vel.norm() - s.player_speed_max);
  int first = -1, best = -1, old = -1;
  double old_gap = 100.0, safest = 10.0;
  Vec2 ball = v.ball.pos, ball_vel = v.ball.vel, prev = v.ball.pos;
  for (int n = 0; n <= kPredictionCycles && (first < 0 || n <= first + 20); ++n) {
    if (n > 0) {
      prev = ball;
      ball += ball_vel;
      ball_vel *= s.ball_decay;
    }
    if (std::abs(ball.x) > kPitchHalfLength || std::abs(ball.y) > kPitchHalfWidth) break;
    const Vec2 speed = n == 0 ? v.ball.vel : ball - prev;
    const Vec2 rolled = rolled_out(v.pos, v.vel, n);
    if (rolled.dist(ball) / s.player_speed_max > n + max_kick) continue;
    // Skip the simulations whose result could change nothing below: where no n dashes
    // can bring the player within reach, and past the first point all but a point near
    // the remembered one or, while the best is not yet safe, one within 3 cycles of the
    // best or remembered one.
    if ((v.pos + v.vel * player_roll(n)).dist2(ball) >= reach_bound(n, excess)) continue;
    const bool may_be_old = speed.norm() > 0.6 && ball.dist(memory.point) < std::min(1.0, old_gap);
    const bool may_be_best =
        first < 0 || ((n <= best + 3 || (old >= 0 && n <= old + 3)) && safest > 0.5 * max_kick);
    if (!may_be_old && !may_be_best) continue;
    BodyState sim = me;
    for (int i = 0; i < n; ++i) simulate_move_to_in(sim, ball, n - i, 2.5);
    const double gap = sim.pos.dist(ball);
    if (gap >= max_kick) continue;
    if (first < 0) first = best = n;
    if (ball.dist(memory.point) < std::min(1.0, old_gap) && gap < 0.7 * max_kick &&
        speed.norm() > 0.6) {
      old = n;
      safest = gap;
      old_gap = ball.dist(memory.point);
    } else if (gap < safest && safest > 0.5 * max_kick &&
               (n <= best + 3 || (old >= 0 && n <= old + 3)) &&
               std::abs(ball.x) < kSaferHalfLength && std::abs(ball.y) < kSaferHalfWidth) {
      best = n;
      safest = gap;
      if (old == best - 1) old = best;
    }
  }
  const int chosen = (old >= 0 && !(best > old + 2)) ? old : (first >= 0 ? first : kNoInterception);
  const Vec2 point = ball_after(v, chosen);
  memory.point = point;
  // The close intercept only matters for a point under 3 cycles away (the framework
  // computes it first; it depends on the view alone).
  if (chosen < 3) {
    if (const std::optional<Command> close = intercept_close(v)) return *close;
  }
  const Vec2 rolled = rolled_out(v.pos, v.vel, chosen);
  // Already where the ball will be: do not move; [FW] intercept then turns to the point
  // 1 m up its own x axis from the player.
  if (rolled.dist(point) < 0.5) return turn_to_point(v, v.pos + forward(v));
  return move_to_in(me, point, std::max(1, chosen), 2.5);
}

bool Skills::move_turns(const BodyState& b, Vec2 target, int cycles, double dist_back,
                        Vec2& to) const {
  // [FW] WorldModel::predictCommandToMoveToPos / predictCommandTurnTowards: turn only when
  // the target lies farther than 0.9 (2 beyond 10 m, 3 beyond 20 m) kickable distances
  // from the body line, seen from where the player will have rolled to after
  // min(cycles, 4) cycles, or behind and farther than dist_back.
  to = target - rolled_out(b.pos, b.vel, cycles);
  const double dist2 = b.pos.dist2(target);
  const double ratio = dist2 > 400.0 ? 3.0 : dist2 > 100.0 ? 2.0 : 0.9;
  return std::abs(b.body.cross(to)) > ratio * params_.server.kickable_distance() ||
         (to.norm2() > dist_back * dist_back && to.dot(b.body) < 0.0);
}

Command Skills::move_to_in(const BodyState& b, Vec2 target, int cycles, double dist_back) const {
  // Turn as move_turns says, else dash with the power that arrives in `cycles` cycles.
  Vec2 to;
  if (move_turns(b, target, cycles, dist_back, to))
    return turn_body(b.body_deg, b.vel, to.dir_deg());
  return Command::dash(power_for_dash(b, target, cycles));
}

void Skills::simulate_move_to_in(BodyState& b, Vec2 target, int cycles, double dist_back) const {
  // predict_move(b, move_to_in(b, ...)) without the round trip through degrees: a turn
  // that the moment limit does not cut short leaves the body facing `to` exactly.
  const ServerParams& s = params_.server;
  Vec2 to;
  if (!move_turns(b, target, cycles, dist_back, to)) {
    b.vel += b.body * dash_acceleration(s, power_for_dash(b, target, cycles));
    if (b.vel.norm2() > s.player_speed_max * s.player_speed_max)
      b.vel = b.vel.with_norm(s.player_speed_max);
    b.pos += b.vel;
    b.vel *= s.player_decay;
    return;
  }
  const double want = std::atan2(b.body.cross(to), b.body.dot(to)) * kRadToDeg;
  const double inertia = 1.0 + s.inertia_moment * b.vel.norm();
  const double moment = std::clamp(want * inertia, s.min_moment, s.max_moment);
  b.body_deg = norm_deg(b.body_deg + moment / inertia);
  if (moment == want * inertia && to.norm2() > 0.0) {
    b.body = to * (1.0 / to.norm());
  } else {
    b.body = Vec2::polar(1.0, b.body_deg);
  }
  b.pos += b.vel;
  b.vel *= s.player_decay;
}

void Skills::predict_move(BodyState& b, const Command& c) const {
  const ServerParams& s = params_.server;
  if (c.kind == Command::Kind::turn) {
    b.body_deg = norm_deg(b.body_deg + c.moment / (1.0 + s.inertia_moment * b.vel.norm()));
    b.body = Vec2::polar(1.0, b.body_deg);
  } else if (c.kind == Command::Kind::dash) {
    b.vel += b.body * dash_acceleration(s, c.power);
    if (b.vel.norm2() > s.player_speed_max * s.player_speed_max)
      b.vel = b.vel.with_norm(s.player_speed_max);
  }
  b.pos += b.vel;
  b.vel *= s.player_decay;
}

Command Skills::turn_neck_to(const View& v, const Command& body, Vec2 point) const {
  // [UvA] turnNeckToPoint: the neck angle, relative to the body as the command leaves it,
  // that faces the point from where the command leaves us, within the neck's range.
  const ServerParams& s = params_.server;
  BodyState b(v.pos, v.vel, v.body_deg);
  predict_move(b, body);
  const double wanted =
      std::clamp(norm_deg((point - b.pos).dir_deg() - b.body_deg), s.min_neck_angle, s.max_neck_angle);
  return body.with_neck(wanted - v.neck_deg);
}

Command Skills::align_neck(const View& v, const Command& body) const {
  return body.with_neck(-v.neck_deg);  // [UvA] alignNeckWithBody
}

Command Skills::search(const View& v, SkillMemory& memory) const {
  // With 360-degree vision a quarter turn, as the calibration was measured (the two differ
  // only where a search happens at all: at 360 degrees, in an episode's first cycle).
  if (!params_.vision.restricted()) return Command::turn(90.0);
  if (memory.search_time == v.now) return memory.search;
  if (v.now - memory.search_time > 3) {
    // [UvA] isAngInInterval(angBall, angBody, angBody + 180): the ball lies anticlockwise.
    const double to_ball = norm_deg((v.ball.pos - v.pos).dir_deg() - v.body_deg);
    memory.search_sign = to_ball >= 0.0 ? 1 : -1;
  }
  memory.search = turn_to_point(v, v.pos + Vec2::polar(1.0, v.body_deg + 60.0 * memory.search_sign));
  memory.search_time = v.now;
  return memory.search;
}

double Skills::kick_rate(const View& v) const {
  return kick_geometry(params_.server, v.ball.pos - v.pos, v.body_deg).rate;
}

Command Skills::accelerate_ball_to(const View& v, Vec2 vel) const {
  // [UvA] accelerateBallToVelocity: the exact kick when one is possible, otherwise a
  // full-power kick whose result points along `vel`.
  const ServerParams& s = params_.server;
  const double rate = kick_rate(v);
  const Vec2 acc = vel - v.ball.vel;
  if (acc.norm() <= s.ball_accel_max && rate > 0.0) {
    const double power = acc.norm() / rate;
    if (power <= s.max_power) return Command::kick(power, norm_deg(acc.dir_deg() - v.body_deg));
  }
  const double speed = rate * s.max_power;
  const double vd = vel.dir_deg();
  // Component of the ball's velocity across the wanted direction, cancelled by the kick.
  const Vec2 across = Vec2::polar(1.0, vd + 90.0);
  const double cross = v.ball.vel.x * across.x + v.ball.vel.y * across.y;
  double angle = vd;
  if (speed > 0.0 && std::abs(cross) < speed) angle = vd - std::asin(cross / speed) * kRadToDeg;
  return Command::kick(s.max_power, norm_deg(angle - v.body_deg));
}

Command Skills::hold_ball(const View& v, double margin_fraction) const {
  const ServerParams& s = params_.server;
  const NearestOpponent opp = nearest_opponent(v, v.ball.pos, params_);
  double angle = v.body_deg;
  if (opp.id >= 0 && opp.dist < kHoldOpponentRadius) {
    const Belief& o = v.players[static_cast<std::size_t>(opp.id)];
    // From the opponent through us, turned 45 degrees away from where it is heading.
    angle = (v.pos - o.pos).dir_deg();
    angle += norm_deg(angle - o.body_deg) >= 0.0 ? 45.0 : -45.0;
  }
  // [FW] holdBall tests "the ball already lies where it should" against the point
  // margin_fraction metres from the player at the angle *relative to the body*, read as a
  // global direction, and then turns towards the opponents' goal if the ball stays well
  // inside reach. We keep that test as it is: it decides how often the holder kicks the
  // ball (almost every cycle while a taker is near) rather than turning on the spot.
  // That direction is read in the player's own frame, which for a taker is the global
  // one turned half a circle (forward()).
  const double relative = norm_deg(angle - v.body_deg);
  if (v.ball.pos.dist(v.pos + Vec2::polar(margin_fraction, relative + forward(v).dir_deg())) <
      0.3) {
    const Command turn = turn_to_point(v, opponent_goal(v));
    BodyState me{v.pos, v.vel, v.body_deg};
    predict_move(me, turn);
    if (me.pos.dist(ball_after(v, 1)) < 0.85 * s.kickable_distance()) return turn;
  }
  return kick_ball_to_spot(v, angle, margin_fraction);
}

Command Skills::kick_ball_to_spot(const View& v, double abs_deg, double margin_fraction) const {
  // [UvA] kickBallCloseToBody: the kick that puts the ball on the spot next cycle; when
  // that needs more than full power and the ball is moving, stop the ball first.
  const ServerParams& s = params_.server;
  const double dist = s.player_size + s.ball_size + margin_fraction * s.kickable_margin;
  const Vec2 spot = v.pos + v.vel + Vec2::polar(dist, abs_deg);
  const Vec2 shoot = spot - v.ball.pos - v.ball.vel;
  const double rate = kick_rate(v);
  double power = rate > 0.0 ? shoot.norm() / rate : 1e300;
  if (power > s.max_power) {
    if (v.ball.vel.norm() > 0.1) return freeze_ball(v);
    power = s.max_power;
  }
  return Command::kick(power, norm_deg(shoot.dir_deg() - v.body_deg));
}

Command Skills::freeze_ball(const View& v) const {
  // [UvA] freezeBall: cancel the ball's velocity so it stops where it is; if it would then
  // lie too far out, pull it to a point inside the kickable area instead.
  const ServerParams& s = params_.server;
  const double rate = kick_rate(v);
  const double speed = v.ball.vel.norm();
  const double power = rate > 0.0 ? std::min(speed / rate, s.max_power) : s.max_power;
  const Vec2 me_next = v.pos + v.vel;
  const Vec2 stopped = v.ball.pos + v.ball.vel - v.ball.vel.with_norm(power * rate);
  if (stopped.dist(me_next) < 0.8 * s.kickable_distance()) {
    return Command::kick(power, norm_deg(v.ball.vel.dir_deg() + 180.0 - v.body_deg));
  }
  const Vec2 to = me_next + (v.ball.pos - me_next)
                                .with_norm(std::min(0.7 * s.kickable_distance(),
                                                    v.ball.pos.dist(me_next) - 0.1));
  return accelerate_ball_to(v, to - v.ball.pos);
}

double Skills::kick_speed_to_travel(double dist, double end_speed) const {
  // [UvA] getKickSpeedToTravel: the geometric series from the end speed backwards, with
  // ratio 1 / ball_decay, cut to a whole number of terms; the first speed is then
  // end_speed / decay^n (spec section 6: about 1.85 m/cycle for 10 m at end speed 1.2).
  const double decay = params_.server.ball_decay;
  if (end_speed < 0.0001) return dist * (1.0 - decay);
  const double ratio = 1.0 / decay;
  const double terms = std::log(dist * (ratio - 1.0) / end_speed + 1.0) / std::log(ratio);
  return end_speed * std::pow(ratio, std::rint(terms));
}

Command Skills::kick_to(const View& v, Vec2 target, double end_speed) const {
  // [UvA] kickTo.
  const ServerParams& s = params_.server;
  const Vec2 path = target - v.ball.pos;
  const double speed = kick_speed_to_travel(path.norm(), end_speed);
  Vec2 vel = Vec2::polar(speed, path.dir_deg());
  // If the ball would end inside our own body next cycle, lengthen or shorten its first
  // step to pass us by: to the foot of the player on the ball's line, plus or minus the
  // touching distance.
  const double body = s.ball_size + s.player_size;
  if ((v.pos + v.vel).dist(v.ball.pos + vel) < body) {
    const Vec2 u = vel.with_norm(1.0);
    const Vec2 foot = v.ball.pos + u * (v.pos - v.ball.pos).dot(u);
    double dist = v.ball.pos.dist(foot);
    dist += speed < dist ? -body : body;
    vel = u * dist;
  }
  const double rate = kick_rate(v);
  if (vel.norm() > s.ball_speed_max) {
    // Out of reach at any power: kick anyway if a full-power kick along the path still
    // gives the ball player_when_to_kick (0.85) of the maximum acceleration; else, if the
    // ball lies well for kicking, stop it, or put it in front of the body.
    const double power_speed = rate * s.max_power;
    const Vec2 u = vel.with_norm(1.0);
    const double cross = v.ball.vel.x * -u.y + v.ball.vel.y * u.x;
    if (std::abs(cross) < power_speed) {
      const double angle = path.dir_deg() - std::asin(cross / power_speed) * kRadToDeg;
      if ((v.ball.vel + Vec2::polar(power_speed, angle)).norm() > kWhenToKick * s.ball_accel_max)
        return accelerate_ball_to(v, vel);
    }
    if (rate > kWhenToKick * s.kick_power_rate) return freeze_ball(v);
    return kick_ball_to_spot(v, v.body_deg, kCloseKickRatio);
  }
  const double opponent_dist = nearest_opponent(v, v.ball.pos, params_).dist;
  const double needed = rate > 0.0 ? (vel - v.ball.vel).norm() / rate : 1e300;
  // 1.05: the kick cannot be exact anyway; 1.30 when an opponent is within 2 m of the ball.
  if (needed <= 1.05 * s.max_power || (opponent_dist < 2.0 && needed <= 1.30 * s.max_power))
    return accelerate_ball_to(v, vel);
  return kick_ball_to_spot(v, v.body_deg, kCloseKickRatio);  // a better kick next cycle
}

}  // namespace testbed::keepaway
