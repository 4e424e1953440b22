// The framework's say and hear rules, used under restricted vision (perception.hpp
// SayMessage): [FW] KeepawayPlayer::makeSayMessage, WorldModelSayMsgTypes.cc
// (WMBallInfo, WMOppPos, WMOurPos ::process), [UvA] WorldModel::processPerfectHearInfo,
// processPerfectHearInfoBall. With 360-degree vision every player sees everything on two
// cycles of three and the older rules of WorldModel::hear are kept (docs/keepaway.md).
#include <cmath>

#include "sims/keepaway/perception.hpp"

namespace testbed::keepaway {

namespace {

// [FW] SayMsgDataTypes: a value in [lo, lo + range) is sent as one of 73 characters
// (the index truncated, clamped to the ends) and read back as its cell's lower edge.
constexpr int kChars = 73;
double carried(double v, double lo, double range) {
  int index = static_cast<int>((v - lo) / range * kChars);
  index = index < 0 ? 0 : index >= kChars ? kChars - 1 : index;
  return static_cast<double>(index) / kChars * range + lo;
}
Vec2 carried_pos(Vec2 p) { return {carried(p.x, -53.0, 106.0), carried(p.y, -34.0, 68.0)}; }
Vec2 carried_vel(Vec2 v) { return {carried(v.x, -2.7, 5.4), carried(v.y, -2.7, 5.4)}; }

// [FW] Object::getConfidenceFromTimeDiff less the 0.01 the hearers take off, and the cycle
// [UvA] getTimeFromConfidence dates such information to.
double heard_confidence(int cycles) { return 1.0 - cycles / 100.0 - 0.01; }
long dated(long now, double confidence) { return now - std::lround((1.0 - confidence) * 100.0); }

constexpr double kSayRange = 20.0;  // m: [FW] good ball information is nearer than this
constexpr double kVelocityJump = 0.3;  // m/cycle: a heard velocity this far off replaces ours

}  // namespace

SayMessage WorldModel::say_as_framework(const Command& c, const Params& params) const {
  const ServerParams& s = params.server;
  const double reach = s.kickable_distance();
  SayMessage m;
  m.time = view_.now;
  m.speaker = view_.self;
  const Belief& ball = view_.ball;
  const double ball_dist = ball.pos.dist(view_.pos);
  // Where the command leaves the ball and us ([UvA] predictBallInfoAfterCommand,
  // predictAgentPosAfterCommand): act() has worked out our kick and our step.
  const Vec2 ball_vel_after = ball.vel + own_kick_;
  const Vec2 ball_after = ball.pos + ball_vel_after;
  const Vec2 me_after = view_.pos + (own_step_.norm() > 0.0 ? own_step_ : view_.vel);
  const bool seen_now = ball.time == view_.now;
  if ((seen_now && ball.motion_time == view_.now && ball_dist < kSayRange) ||
      (seen_now && ball_dist < params.vision.visible_distance) ||
      (ball_dist < reach && ball_after.dist(me_after) > reach)) {
    m.has_ball = true;
    m.ball_pos = ball.pos;
    m.ball_vel = ball.vel;
    if (ball_dist < reach) {
      // Kicked away: the ball as the kick leaves it; else where it is, standing.
      const bool away = c.kind == Command::Kind::kick &&
                        ball_after.dist(view_.pos + view_.vel) > reach + 0.2;
      m.ball_cycles = away ? 0 : 1;
      if (away) {
        m.ball_pos = ball_after;
        m.ball_vel = ball_vel_after * s.ball_decay;
      } else {
        m.ball_vel = Vec2{};
      }
    }
    m.ball_pos = carried_pos(m.ball_pos);
    m.ball_vel = carried_vel(m.ball_vel);
  }
  // The nearest opponent seen this cycle within visible_distance.
  double nearest = 1e300;
  for (int id = 0; id < params.num_players(); ++id) {
    const Belief& o = view_.players[static_cast<std::size_t>(id)];
    if (!params.opponents(view_.self, id) || o.time != view_.now) continue;
    const double d = o.pos.dist(view_.pos);
    if (d < params.vision.visible_distance && d < nearest) {
      nearest = d;
      m.opponent = id;
      m.opponent_pos = carried_pos(o.pos);
    }
  }
  // The framework adds its own place when there is room, but its hearers take every
  // message for their own ([FW] processPlayerMessage decodes with the hearer's number as
  // the sender's), so WMOurPos never changes a belief: it is left out.
  return m;
}

void WorldModel::hear_as_framework(const SayMessage& m, const Params& params) {
  if (m.time < 0 || m.speaker == view_.self) return;
  const long now = view_.now;
  Belief& ball = view_.ball;
  if (m.has_ball) {
    Vec2 pos = m.ball_pos, vel = m.ball_vel;
    for (int i = 0; i < m.ball_cycles; ++i) {
      pos += vel;
      vel *= params.server.ball_decay;
    }
    const double dist = ball.pos.dist(view_.pos);
    const bool never_seen = ball.time == Belief{}.time;  // or forgotten by removeGhosts
    const bool stale = ball.motion_time < now - 3 && dist > 3.0;
    const bool moved = ball.motion_time < now - m.ball_cycles &&
                       vel.dist(ball.vel) > kVelocityJump && dist > 3.0;
    const double conf = heard_confidence(m.ball_cycles);
    if ((never_seen || stale || moved) &&
        (view_.confidence(ball) < conf || vel.dist(ball.vel) > kVelocityJump)) {
      ball.pos = pos;
      ball.vel = vel;
      ball.time = dated(now, conf);
    }
  }
  // A heard player stands where it was said to be ([UvA] processPerfectHearInfo: velocity
  // nil), when that is fresher than what we have.
  const auto place = [&](int id, Vec2 pos, double conf) {
    Belief& b = view_.players[static_cast<std::size_t>(id)];
    if (view_.confidence(b) >= conf) return;
    b.pos = pos;
    b.vel = Vec2{};
    b.time = dated(now, conf);
  };
  if (m.opponent >= 0) place(m.opponent, m.opponent_pos, heard_confidence(1));
}

}  // namespace testbed::keepaway
