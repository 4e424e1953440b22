#include "sims/keepaway/perception.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "sims/keepaway/world.hpp"

namespace testbed::keepaway {

namespace {
double quantise(double v, double q) { return std::rint(v / q) * q; }

// The log-distance step of the server's distance quantisation (quantize_step 0.1).
double log_step(double d) { return std::rint(std::log(d + 1e-10) / 0.1); }

// The server's quantised distances for whole log steps and the unit vectors of whole
// degrees, computed once: exp and sincos per object per see were a tenth of a cycle.
struct QuantTables {
  static constexpr int kSteps = 100;  // log steps -100..100: 4.5e-5 m to 22 km
  std::array<double, 2 * kSteps + 1> dist{};
  std::array<Vec2, 361> unit{};  // -180..180 degrees
  QuantTables() {
    for (int k = -kSteps; k <= kSteps; ++k)
      dist[static_cast<std::size_t>(k + kSteps)] = quantise(std::exp(k * 0.1), 0.1);
    for (int deg = -180; deg <= 180; ++deg)
      unit[static_cast<std::size_t>(deg + 180)] = Vec2::polar(1.0, deg);
  }
};
const QuantTables& tables() {
  static const QuantTables t;
  return t;
}

// What one see reports about an object, turned back into a global belief. `body` is the
// unit vector of self.body_deg.
Belief observe(const View& self, Vec2 body, const Mover& obj, bool with_velocity, double body_deg,
               bool with_body, long now) {
  const QuantTables& q = tables();
  const Vec2 rel = obj.pos - self.pos;
  const double d = rel.norm();
  const double step = log_step(d);
  // rcssserver visualsenderplayer.cpp: Quantize(exp(Quantize(log(d + EPS), 0.1)), 0.1).
  const double dq = std::abs(step) <= QuantTables::kSteps
                        ? q.dist[static_cast<std::size_t>(step + QuantTables::kSteps)]
                        : quantise(std::exp(step * 0.1), 0.1);
  // The direction relative to the body, to the degree; the reported one is the body's
  // turned by that many degrees.
  const double dir_q = quantise(direction_from_head(body, rel), 1.0);
  const Vec2 turn = q.unit[static_cast<std::size_t>(dir_q + 180.0)];
  const Vec2 dir{body.x * turn.x - body.y * turn.y, body.x * turn.y + body.y * turn.x};
  Belief b;
  b.time = now;
  b.pos = self.pos + dir * dq;
  if (with_velocity && d > 0.0) {
    const Vec2 rv = obj.vel - self.vel;
    const Vec2 e = rel * (1.0 / d);
    const double dist_chng = rv.dot(e);
    const double dir_chng = rv.dot(Vec2{-e.y, e.x}) / d * kRadToDeg;
    // rcssserver QuantizeObservation::calcVel: the relative change to 0.02, times the
    // reported distance.
    const double dist_chng_q = dq * quantise(dist_chng / d, 0.02);
    const double dir_chng_q = quantise(dir_chng, 0.1);
    const Vec2 perp_q{-dir.y, dir.x};
    b.vel = self.vel + dir * dist_chng_q + perp_q * (dir_chng_q * kDegToRad * dq);
  }
  if (with_body) b.body_deg = quantise(norm_deg(body_deg), 1.0);
  return b;
}

Vec2 sensed_velocity(const Player& me, double believed_head_deg) {
  // [RS] BodySenderPlayerV6::sendVelocity: the speed to 0.01 m/cycle, its direction to the
  // degree relative to the head; the player turns it into a global velocity with the head
  // direction it believes in.
  const double speed = quantise(me.vel.norm(), 0.01);
  if (speed == 0.0) return Vec2{};
  return Vec2::polar(speed, believed_head_deg + quantise(norm_deg(me.vel.dir_deg() - me.body_deg -
                                                                  me.neck_deg),
                                                         1.0));
}

}  // namespace

bool opponent_controls_ball(const View& v, Vec2 ball, const Params& params, bool unless_mine) {
  const double reach = params.server.kickable_distance();
  if (unless_mine && v.pos.dist(ball) <= reach) return false;
  for (int id = 0; id < params.num_players(); ++id) {
    const Belief& o = v.players[static_cast<std::size_t>(id)];
    if (params.opponents(v.self, id) && v.confidence(o) >= kPlayerConfidenceThreshold &&
        o.pos.dist(ball) < reach)
      return true;
  }
  return false;
}

NearestOpponent nearest_opponent(const View& v, Vec2 p, const Params& params) {
  NearestOpponent n;
  for (int id = 0; id < params.num_players(); ++id) {
    const Belief& b = v.players[static_cast<std::size_t>(id)];
    if (!params.opponents(v.self, id) || v.confidence(b) < kPlayerConfidenceThreshold) continue;
    const double d = b.pos.dist(p);
    if (d < n.dist) {
      n.dist = d;
      n.id = id;
    }
  }
  return n;
}

void full_view(const World& truth, int self, long cycle, View& view) {
  true_view(truth, self, cycle, view);
  if (opponent_controls_ball(view, view.ball.pos, truth.params(), true)) view.ball.vel = Vec2{};
}

double quantise_distance(double d) { return quantise(std::exp(log_step(d) * 0.1), 0.1); }

void true_view(const World& truth, int self, long cycle, View& view) {
  view.self = self;
  view.now = cycle;
  const Player& me = truth.player(self);
  view.pos = me.pos;
  view.vel = me.vel;
  view.body_deg = me.body_deg;
  view.ball = Belief::seen(truth.ball().pos, truth.ball().vel, 0.0, cycle);
  for (int i = 0; i < truth.num_players(); ++i) {
    const Player& p = truth.player(i);
    view.players[static_cast<std::size_t>(i)] = Belief::seen(p.pos, p.vel, p.body_deg, cycle);
  }
}

SeeSchedule SeeSchedule::synch(int start_think, int interval, int rotation) {
  // The window's visual ticks (ms) and, for each, the cycle whose state it shows: the
  // step at 300 ms comes before that tick's visuals, so it shows the next window's first.
  constexpr std::array<int, 8> kTickMs{40, 80, 120, 150, 190, 230, 270, 300};
  constexpr std::array<int, 8> kTickCycle{0, 0, 1, 1, 1, 2, 2, 0};
  constexpr std::array<int, 3> kThinkMs{80, 180, 280};
  if (start_think < 0 || start_think > 2 || interval < 1 || 8 % interval != 0) {
    throw std::invalid_argument(
        "SeeSchedule::synch: start_think must be in {0, 1, 2} and interval in {1, 2, 4, 8}");
  }
  // The count starts after the last tick at or before the think (the loop sends visuals
  // before the think).
  int last = 0;
  while (last + 1 < 8 && kTickMs[static_cast<std::size_t>(last + 1)] <=
                             kThinkMs[static_cast<std::size_t>(start_think)])
    ++last;
  SeeSchedule s;
  s.rotation = rotation;
  s.by_cycle.fill(false);
  for (int k = 1; k <= 8 / interval; ++k) {
    const auto tick = static_cast<std::size_t>((last + k * interval) % 8);
    const auto cycle = static_cast<std::size_t>(kTickCycle[tick]);
    // The see at 190 ms comes after its cycle's decision; from a start at a think it
    // only comes with one at 120 or 150 ms, which shows the same state before the decision.
    if (kTickMs[tick] % 300 <= kThinkMs[cycle]) s.by_cycle[cycle] = true;
  }
  return s;
}

void WorldModel::reset(int self, SeeSchedule schedule, Rng rng) {
  view_ = View{};
  view_.self = self;
  schedule_ = schedule;
  rng_ = rng;
  own_kick_ = Vec2{};
  kicked_ = false;
  own_vel_ = Vec2{};
  own_step_ = Vec2{};
  turned_deg_ = 0.0;
  body_known_ = false;
  ball_seen_pos_ = Vec2{};
  ball_seen_time_ = Belief{}.time;
  see_correction_ = Vec2{};
  collided_ = false;
  last_collision_ = Belief{}.time;
}

void WorldModel::act(const Command& c, const Params& params) {
  const ServerParams& s = params.server;
  // The step and the velocity this command should leave us with, as the server moves us
  // without noise: what the next body sense is compared with to detect a collision. [UvA]
  // updateAgentAndBallAfterSense predicts only the commands that move us (a dash, a turn:
  // predictStateAfterDash / Turn roll us a cycle on); after a kick, or no command, it keeps
  // our last position and velocity as they were.
  own_vel_ = view_.vel;
  own_step_ = Vec2{};
  if (c.kind == Command::Kind::dash || c.kind == Command::Kind::turn) {
    if (c.kind == Command::Kind::dash)
      own_vel_ += Vec2::polar(dash_acceleration(s, std::clamp(c.power, s.min_power, s.max_power)),
                              view_.body_deg);
    if (own_vel_.norm() > s.player_speed_max) own_vel_ = own_vel_.with_norm(s.player_speed_max);
    own_step_ = own_vel_;
    own_vel_ *= s.player_decay;
  }
  // [UvA] predictStateAfterTurn: the turn as commanded, without the server's turn noise
  // (the body sense does not report the body direction; only the next see corrects it).
  turned_deg_ = c.kind == Command::Kind::turn ? std::clamp(c.moment, s.min_moment, s.max_moment) /
                                                    (1.0 + s.inertia_moment * view_.vel.norm())
                                              : 0.0;
  own_kick_ = Vec2{};
  kicked_ = c.kind == Command::Kind::kick;
  if (!kicked_) return;
  const Vec2 rel = view_.ball.pos - view_.pos;
  if (rel.norm() > s.kickable_distance()) return;  // the server will ignore it
  const double power = std::clamp(c.power, 0.0, s.max_power);
  own_kick_ =
      Vec2::polar(kick_geometry(s, rel, view_.body_deg).rate * power, view_.body_deg + c.dir_deg);
  if (own_kick_.norm() > s.ball_accel_max) own_kick_ = own_kick_.with_norm(s.ball_accel_max);
}

void WorldModel::sense(const World& truth, long cycle, const Params& params) {
  view_.now = cycle;
  const Player& me = truth.player(view_.self);
  // Our body direction: on a cycle with a see, what the lines and flags give ([UvA]
  // calculateStateAgent: within a fraction of a degree, taken as exact); in between, the
  // last one turned as we commanded, so a noisy turn misleads us until the next see.
  const bool sees = schedule_.sees(cycle);
  const bool first = !body_known_;
  view_.body_deg = sees || first ? me.body_deg : norm_deg(view_.body_deg + turned_deg_);
  body_known_ = true;
  // [UvA] updateAgentAndBallAfterSense: our velocity is the body sense's; our position is
  // first predicted from our commands (what the collision test compares with), then, unless
  // the body sense shows a collision (with the ball or with a player: our position then
  // stays what the commands predicted), moved on by what the sensed velocity says we
  // travelled last cycle (speed over player_decay), so the server's movement noise reaches
  // our belief only through the quantised body sense. A see then places us by the flags
  // ([UvA] particle filter: within centimetres, taken as exact; so is our place at the
  // start of an episode).
  view_.neck_deg = me.neck_deg;
  const Vec2 last_pos = view_.pos;
  const Vec2 sensed = sensed_velocity(me, view_.body_deg + view_.neck_deg);
  view_.vel = first ? me.vel : sensed;
  view_.pos = first ? me.pos : last_pos + own_step_;
  // Then everything else predicted a cycle on, the ball corrected when the body sense shows
  // we ran into it; then, on 2 cycles of 3 (a see every 150 ms), the see.
  predict(params);
  collided_ = !first && collision_sensed(params);
  if (collided_) last_collision_ = cycle;
  if (!first) {
    if (!collided_) {
      view_.pos = last_pos + sensed * (1.0 / params.server.player_decay);
    } else if (ball_nearer_than_players(params)) {
      Belief& ball = view_.ball;
      // [UvA] updateBallForCollision: the ball 0.2 m from us on its side, velocity * -0.1.
      ball.pos = view_.pos + (ball.pos - view_.pos).with_norm(0.2);
      ball.vel *= -0.1;
    }
  }
  if (sees) {
    see_correction_ = me.pos - view_.pos;  // [UvA] agent position difference
    view_.pos = me.pos;
  }
  store_own_belief();
  if (sees) see(truth, params);
}

void WorldModel::store_own_belief() {
  view_.players[static_cast<std::size_t>(view_.self)] =
      Belief::seen(view_.pos, view_.vel, view_.body_deg, view_.now);
}

bool WorldModel::collision_sensed(const Params& params) const {
  // [UvA] updateAgentAndBallAfterSense's test: the sensed velocity (view_.vel, as the
  // body sense reports it) is nil where we should be moving, or nil with the ball inside
  // our body, or, the ball near, it has turned back on both axes (or is small) and shrunk
  // below a quarter of what we expected.
  const ServerParams& s = params.server;
  constexpr double kEpsilon = 1e-4;  // [UvA] EPSILON
  const double sensed = view_.vel.norm();
  const double ball_dist = view_.pos.dist(view_.ball.pos);
  const auto turned = [](double expected, double got) {
    return (expected < 0.0) != (got < 0.0) || std::abs(expected) < 0.08;
  };
  return (sensed < kEpsilon && own_vel_.norm() > 0.01 && ball_dist < 0.8) ||
         (ball_dist < s.player_size + s.ball_size && sensed < kEpsilon) ||
         (ball_dist < s.kickable_distance() + 0.5 && sensed > kEpsilon &&
          turned(own_vel_.x, view_.vel.x) && turned(own_vel_.y, view_.vel.y) &&
          sensed < 0.25 * own_vel_.norm());
}

bool WorldModel::ball_nearer_than_players(const Params& params) const {
  // [UvA] the collision was with the ball when it is nearer than any player we believe
  // in (else we hit a player, and the ball's belief stays as predicted).
  const double ball_dist = view_.pos.dist(view_.ball.pos);
  for (int id = 0; id < params.num_players(); ++id) {
    const Belief& b = view_.players[static_cast<std::size_t>(id)];
    if (id != view_.self && view_.confidence(b) >= kPlayerConfidenceThreshold &&
        b.pos.dist(view_.pos) <= ball_dist)
      return false;
  }
  return true;
}

void WorldModel::see(const World& truth, const Params& params) {
  const long now = view_.now;
  const ServerParams& s = params.server;
  const VisionParams& vision = params.vision;
  // Directions are reported relative to the head. At a see we know our own place, body
  // and neck exactly (see the header), so our head is the true one the server's cone is
  // centred on.
  const Vec2 head = Vec2::polar(1.0, view_.body_deg + view_.neck_deg);
  // What the server sends of an object at `pos`.
  const auto sight_of = [&](Vec2 pos) {
    if (!vision.restricted()) return Sight::full;
    const Vec2 rel = pos - view_.pos;
    return sight(vision, direction_from_head(head, rel), rel.norm());
  };
  // [UvA] processNewObjectInfo ignores an object seen without its distance (low quality).
  const bool placed = vision.quality == ViewQuality::high;
  // The rand values the server announces: its own, as this world's noise scales them.
  const double ball_rand = s.ball_rand * params.noise.movement;
  const double player_rand = s.player_rand * params.noise.movement;
  // [RS] VisualSenderPlayerV1 calcNoVelProb: beyond unum_far_length an object comes
  // without its velocity (a player also without its number and body direction) with a
  // probability growing linearly with the reported distance to 1 at unum_too_far_length.
  const auto without_velocity = [&](double d) {
    // The reported distance is at most d e^0.05 + 0.05 (a log step, then 0.1 m): it
    // cannot pass unum_far_length below 18.9 m.
    if (d < 18.9) return false;
    const double p = (quantise_distance(d) - kUnumFarLength) / (kUnumTooFarLength - kUnumFarLength);
    return p >= 1.0 || (p > 0.0 && rng_.bernoulli(p));
  };
  // [UvA] updateAfterSeeMessage: the players first, then the ball. An object outside the
  // cone but within visible_distance comes under its close name: distance and direction
  // only, as a far one without its velocity.
  std::array<bool, kMaxPlayers> seen{};
  for (int i = 0; i < truth.num_players(); ++i) {
    if (i == view_.self) continue;
    const Player& p = truth.player(i);
    const Sight sighted = sight_of(p.pos);
    if (sighted == Sight::unseen || !placed) continue;
    seen[static_cast<std::size_t>(i)] = true;
    Belief& slot = view_.players[static_cast<std::size_t>(i)];
    const bool full = sighted == Sight::full && !without_velocity(p.pos.dist(view_.pos));
    Belief b = observe(view_, head, p, full, p.body_deg, full, now);
    if (!full) {
      // [UvA] calculateStatePlayer: no change information, so the predicted velocity
      // stays, and so does the body direction. (A player seen without its number is
      // matched to the nearest belief by [UvA] mapUnknownPlayers; we match it rightly.)
      b.vel = slot.vel;
      b.body_deg = slot.body_deg;
    }
    // [UvA] calculateStatePlayer: a speed beyond what noise allows is the maximum.
    if (b.vel.norm() >= (1.0 + player_rand) * s.player_speed_max)
      b.vel = b.vel.with_norm(s.player_speed_max);
    b.seen_pos = b.pos;
    b.seen_vel = full ? b.vel : slot.seen_vel;
    b.motion_time = full ? now : slot.motion_time;
    slot = b;
  }
  const Sight ball_sighted = sight_of(truth.ball().pos);
  const bool ball_seen = ball_sighted != Sight::unseen && placed;
  if (ball_seen) {
    const bool ball_velocity =
        ball_sighted == Sight::full && !without_velocity(truth.ball().pos.dist(view_.pos));
    Belief seen_ball = observe(view_, head, truth.ball(), ball_velocity, 0.0, false, now);
    if (!ball_velocity) seen_ball.vel = velocity_from_positions(seen_ball.pos, view_.ball.vel, params);
    const long motion_time = ball_velocity ? now : view_.ball.motion_time;
    view_.ball = see_ball(seen_ball, view_.ball.vel, ball_velocity, ball_rand, params);
    view_.ball.motion_time = motion_time;  // [UvA] getTimeChangeInformation (say.cpp)
    ball_seen_pos_ = view_.ball.pos;
    ball_seen_time_ = now;
  }
  if (vision.restricted()) remove_ghosts(seen, ball_seen, params);
}

void WorldModel::remove_ghosts(const std::array<bool, kMaxPlayers>& seen, bool ball_seen,
                               const Params& params) {
  // [UvA] removeGhosts, in the head's frame. The agent takes its cone from its view width
  // alone (SoccerTypes::getHalfViewAngleValue: 22.5, 45 or 90 degrees each side), and
  // trusts only 65 % of it.
  const VisionParams& vision = params.vision;
  VisionParams believed = vision;
  believed.visible_angle = 90.0;
  const double half_view = believed.cone_deg() * 0.5;
  const double trusted = 0.65 * half_view;
  const double head_deg = norm_deg(view_.body_deg + view_.neck_deg);
  const auto relative = [&](Vec2 p) { return norm_deg((p - view_.pos).dir_deg() - head_deg); };
  const auto forget = [](Belief& b) { b.time = Belief{}.time; };
  const bool keeper = view_.self < params.keepers;
  const int first_opponent = keeper ? params.keepers : 0;
  const int opponents = keeper ? params.takers : params.keepers;
  Belief& ball = view_.ball;
  // A ball expected well inside the cone, or within the close range, but not seen: at the
  // feet of a nearby opponent (also unseen, for the cone) if there is one, else forgotten.
  if (!ball_seen && std::abs(relative(ball.pos)) < trusted) {
    const NearestOpponent opp = nearest_opponent(view_, ball.pos, params);
    if (opp.dist < 2.0 &&
        view_.pos.dist(view_.players[static_cast<std::size_t>(opp.id)].pos) < 4.5 &&
        !seen[static_cast<std::size_t>(opp.id)])
      ball.pos = view_.players[static_cast<std::size_t>(opp.id)].pos;
    else
      forget(ball);
  }
  if (!ball_seen && view_.pos.dist(ball.pos) < 0.9 * vision.visible_distance) {
    const NearestOpponent opp = nearest_opponent(view_, ball.pos, params);
    if (opp.dist < 2.0)
      ball.pos = view_.players[static_cast<std::size_t>(opp.id)].pos;
    else
      forget(ball);
  }
  // Opponents: one expected in the cone but not seen has moved; near the cone's edge it is
  // put just outside it (if it could have got there), deeper inside it is forgotten. One
  // expected within the close range is put at its edge.
  for (int id = first_opponent; id < first_opponent + opponents; ++id) {
    Belief& o = view_.players[static_cast<std::size_t>(id)];
    if (view_.confidence(o) < kPlayerConfidenceThreshold || seen[static_cast<std::size_t>(id)])
      continue;
    const double rel = relative(o.pos);
    const double dist = view_.pos.dist(o.pos);
    if (std::abs(rel) < trusted) {
      // Which edge: the side it lies on, or, straight ahead (within 10 degrees) and its body
      // seen lately, the side it faces.
      double side = rel;
      if (std::abs(rel) < 10.0 && view_.now - o.motion_time < 4)
        side = relative(o.pos + Vec2::polar(2.0, o.body_deg));
      const double edge = head_deg + (side > 0.0 ? half_view : -half_view);
      if (std::abs(rel) + 20.0 > trusted) {
        const Vec2 moved = view_.pos + Vec2::polar(dist, edge);
        const double reach =
            static_cast<double>(view_.now - o.time) * params.server.player_speed_max;
        if (moved.dist(o.pos) < reach) o.pos = moved;
      } else {
        forget(o);  // (its position still moves out of the close range below, as UvA's)
      }
    }
    if (dist < vision.visible_distance)
      o.pos = view_.pos + Vec2::polar(vision.visible_distance, (o.pos - view_.pos).dir_deg());
  }
}

Vec2 WorldModel::velocity_from_positions(Vec2 seen_pos, Vec2 predicted,
                                         const Params& params) const {
  // [UvA] calculateStateBall: felt within visible_distance, seen 1 or 2 cycles before, the
  // ball's travel between the two sees (less how far our own place was corrected) is its
  // velocity, decayed; over two cycles only when no player was at it, we did not kick and
  // had no collision for 3 cycles (a kick in between would fool it).
  const double decay = params.server.ball_decay;
  const long since = view_.now - ball_seen_time_;
  if (seen_pos.dist(view_.pos) >= params.vision.visible_distance || since < 1 || since > 2 ||
      collided_)
    return predicted;
  const Vec2 travel = seen_pos - ball_seen_pos_ - see_correction_;
  if (since == 1) return travel * decay;
  const Vec2 last = travel * (decay / (1.0 + decay));
  const Vec2 from = seen_pos - last;
  double nearest = 1e300;
  for (int id = 0; id < params.num_players(); ++id) {
    const Belief& b = view_.players[static_cast<std::size_t>(id)];
    if (view_.confidence(b) >= kPlayerConfidenceThreshold) nearest = std::min(nearest, b.pos.dist(from));
  }
  if (nearest > params.server.kickable_distance() && !kicked_ && view_.now - last_collision_ > 3)
    return last * decay;
  return predicted;
}

Belief WorldModel::see_ball(Belief seen, Vec2 predicted_vel, bool with_velocity, double ball_rand,
                            const Params& params) const {
  // [UvA] calculateStateBall, the velocity from the see's change information (without
  // it, far away, the predicted one):
  const ServerParams& s = params.server;
  // averaged with the predicted velocity unless they differ by more than noise explains
  // (a kick, a collision);
  const double noise = 2.0 * ball_rand * predicted_vel.norm();
  if (with_velocity && std::abs(seen.vel.x - predicted_vel.x) <= noise &&
      std::abs(seen.vel.y - predicted_vel.y) <= noise)
    seen.vel = (seen.vel + predicted_vel) * 0.5;
  // zero when an opponent controls it;
  if (opponent_controls_ball(view_, seen.pos, params, true)) {
    seen.vel = Vec2{};
  } else if (seen.vel.norm() > (1.0 + ball_rand) * s.ball_speed_max) {
    // and the maximum when faster than noise allows.
    seen.vel = seen.vel.with_norm(s.ball_speed_max);
  }
  return seen;
}

void WorldModel::predict(const Params& params) {
  // One cycle of the server's motion, without noise, including our own kick.
  view_.ball.vel += own_kick_;
  if (view_.ball.vel.norm() > params.server.ball_speed_max) {
    view_.ball.vel = view_.ball.vel.with_norm(params.server.ball_speed_max);
  }
  view_.ball.pos += view_.ball.vel;
  view_.ball.vel *= params.server.ball_decay;
  // [UvA] updateDynamicObjectForNextCycle: unless we kicked it, a ball that ends next to
  // an opponent stops there (he has it).
  if (!kicked_ && opponent_controls_ball(view_, view_.ball.pos, params, false))
    view_.ball.vel = Vec2{};
  predict_players(params);
  // Predicted beliefs keep the time of their information, so confidence keeps falling.
}

void WorldModel::predict_players(const Params& params) {
  // [UvA] updateAfterSenseMessage -> updateDynamicObjectForNextCycle, for the players
  // believed with player confidence: teammates roll out, except uniform number 1 (the
  // goalie slot, which the keepaway agents inherit: it is left where it was); the
  // opponent nearest the ball (the framework asks for the fastest one) steps 0.3 m
  // towards it; the other opponents step along the pitch with the ball, 0.25 m (0.5 m
  // when the ball moves faster than 1 m/cycle along it) in the direction the ball moves
  // in the player's own frame (the right-hand team sees the pitch mirrored).
  const double decay = params.server.player_decay;
  const bool keeper = view_.self < params.keepers;
  const int first_mate = keeper ? 0 : params.keepers;
  const double mirror = keeper ? 1.0 : -1.0;
  int nearest = -1;
  double nearest_dist = 1e300;
  for (int id = 0; id < params.num_players(); ++id) {
    const Belief& b = view_.players[static_cast<std::size_t>(id)];
    if (!params.opponents(view_.self, id) || view_.confidence(b) < kPlayerConfidenceThreshold)
      continue;
    const double d = b.pos.dist(view_.ball.pos);
    if (d < nearest_dist) {
      nearest_dist = d;
      nearest = id;
    }
  }
  const double ball_vx = mirror * view_.ball.vel.x;
  const double step =
      ball_vx > 0.0 ? (ball_vx > 1.0 ? 0.5 : 0.25) : (ball_vx < -1.0 ? -0.5 : -0.25);
  for (int id = 0; id < params.num_players(); ++id) {
    Belief& b = view_.players[static_cast<std::size_t>(id)];
    if (id == view_.self || view_.confidence(b) < kPlayerConfidenceThreshold) continue;
    if (!params.opponents(view_.self, id)) {
      if (id == first_mate) continue;
      b.pos += b.vel;
    } else if (id == nearest) {
      b.pos += (view_.ball.pos - b.pos).with_norm(0.3);
    } else if (std::abs(b.pos.x) <= kPenaltyX + 5.0) {
      b.pos.x += mirror * step;
    }
    b.vel *= decay;
  }
}

void WorldModel::hear(const Message& m, const Params& params) {
  if (m.time < 0 || m.speaker == view_.self) return;
  // The speaker's estimates were current at m.time; bring them to now.
  auto advance = [&](Belief b, double decay) {
    for (long t = m.time; t < view_.now; ++t) {
      b.pos += b.vel;
      b.vel *= decay;
    }
    return b;
  };
  if (m.ball.time > view_.ball.time) view_.ball = advance(m.ball, params.server.ball_decay);
  if (m.taker >= 0) {
    Belief& t = view_.players[static_cast<std::size_t>(m.taker)];
    if (m.taker_belief.time > t.time) t = advance(m.taker_belief, params.server.player_decay);
  }
}

Message WorldModel::say(const Params& params) const {
  Message m;
  m.time = view_.now;
  m.speaker = view_.self;
  m.ball = view_.ball;
  double best = 1e300;
  for (int i = params.keepers; i < params.num_players(); ++i) {
    const double d = view_.players[static_cast<std::size_t>(i)].pos.dist(view_.pos);
    if (d < best) {
      best = d;
      m.taker = i;
    }
  }
  if (m.taker >= 0) m.taker_belief = view_.players[static_cast<std::size_t>(m.taker)];
  return m;
}

}  // namespace testbed::keepaway
