#include "sims/keepaway/behaviours.hpp"

#include <algorithm>
#include <cmath>

#include "sims/keepaway/state_vars.hpp"

namespace testbed::keepaway {

namespace {
// True when `who` lies in the cone from `from` towards `to` ([UvA] getNrInSetInCone with
// width 0.3): nearer to `from` than `to` is, its foot on the axis between the two, and
// closer to the axis than 0.3 times the foot's distance from `from`. Without a square
// root: with a = to - from and r = who - from, the foot lies r.a / |a| along the axis
// and |r x a| / |a| off it.
bool in_cone(Vec2 from, Vec2 to, Vec2 who) {
  const Vec2 axis = to - from;
  const Vec2 rel = who - from;
  const double along = rel.dot(axis);  // times |a|
  return along > 0.0 && rel.norm2() < axis.norm2() && std::abs(rel.cross(axis)) < 0.3 * along;
}
}  // namespace

bool Behaviours::state_computable(const View& v) const {
  // [FW] keeperStateVars -> sortClosestTo: every keeper and taker believed with player
  // confidence (the keeper nearest the ball, from whose place the state is seen, then
  // always exists: at worst it is the viewer).
  for (int id = 0; id < params_.num_players(); ++id) {
    if (id != v.self &&
        v.confidence(v.players[static_cast<std::size_t>(id)]) < kPlayerConfidenceThreshold)
      return false;
  }
  return true;
}

Command Behaviours::keeper_with_ball(const View& v, int action) const {
  if (action <= 0) return skills_.hold_ball(v, 0.7);  // [FW] holdBall(0.7)
  const auto mates = teammates_by_distance(v, params_);
  const int target = mates[static_cast<std::size_t>(std::min(action, params_.keepers - 1) - 1)];
  // No lead: the target is the receiver's current position (spec section 6).
  return skills_.kick_to(v, v.players[static_cast<std::size_t>(target)].pos,
                         params_.pass_end_speed);
}

Command Behaviours::keeper_without_ball(const View& v, SkillMemory& memory) const {
  if (params_.intercept_model == InterceptModel::framework) {
    // [FW] keeper: the fastest teammate intercepts; the others get open for a pass from
    // where the ball will be when it gets there, by its own cycle estimate (keeperSupport).
    const int fastest = skills_.fastest_teammate(v);
    if (fastest == v.self) return looking(v, skills_.intercept(v, memory), Look::ball);
    return looking(v, get_open(v, skills_.ball_after(v, skills_.cycles_to_ball(v, fastest))),
                   Look::centre);
  }
  const Skills::Interception fastest = skills_.fastest_to_ball(v, 0, params_.keepers);
  if (fastest.player == v.self) return looking(v, skills_.intercept(v, memory), Look::ball);
  return looking(v, get_open(v, fastest.point), Look::centre);
}

Command Behaviours::search(const View& v, SkillMemory& memory) const {
  return looking(v, skills_.search(v, memory), Look::body);
}

Command Behaviours::looking(const View& v, const Command& body, Look look) const {
  if (!params_.vision.restricted()) return body;
  switch (look) {
    case Look::ball:  // [UvA] turnNeckToObject(ball): where it will be next cycle
      return skills_.turn_neck_to(v, body, v.ball.pos + v.ball.vel);
    case Look::centre:  // the keepaway region's centre
      return skills_.turn_neck_to(v, body, Vec2{});
    default:
      return skills_.align_neck(v, body);
  }
}

Vec2 Behaviours::get_open_point(const View& v, Vec2 pass_from) const {
  // [FW] getOpenForPassFromInRectangle: a 5 x 5 grid over the middle 70 % of the region.
  Vec2 best{0.0, 0.0};
  double best_score = 1e300;
  for (int ix = 0; ix < 5; ++ix) {
    for (int iy = 0; iy < 5; ++iy) {
      const Vec2 point{params_.length * 0.35 * (ix - 2) / 2.0,
                       params_.width * 0.35 * (iy - 2) / 2.0};
      // The score only grows, so a point stops counting once it reaches the best so far;
      // the cone test is left for the points that beat it.
      double score = 0.0;
      for (int id = 0; id < params_.num_players() && score < best_score; ++id) {
        if (id != v.self)
          score += 1.0 / std::max(v.players[static_cast<std::size_t>(id)].pos.dist(point), 1e-6);
      }
      if (score >= best_score) continue;
      bool blocked = false;
      for (int t = params_.keepers; t < params_.num_players() && !blocked; ++t) {
        blocked = in_cone(pass_from, point, v.players[static_cast<std::size_t>(t)].pos);
      }
      if (blocked) continue;
      best_score = score;
      best = point;
    }
  }
  return best;  // the centre when every point is blocked
}

Command Behaviours::get_open(const View& v, Vec2 pass_from) const {
  const Vec2 point = get_open_point(v, pass_from);
  if (v.pos.dist(point) < 1.5) return skills_.turn_to_point(v, v.ball.pos);
  return skills_.move_to(v, point);
}

Command Behaviours::taker(const View& v, SkillMemory& memory) const {
  if (ball_lost(v)) return search(v, memory);
  // Takers ordered by their distance to the ball.
  std::array<int, kMaxTakers> order{};
  for (int t = 0; t < params_.takers; ++t) order[static_cast<std::size_t>(t)] = params_.keepers + t;
  std::sort(order.begin(), order.begin() + params_.takers, [&](int a, int b) {
    const double da = v.players[static_cast<std::size_t>(a)].pos.dist(v.ball.pos);
    const double db = v.players[static_cast<std::size_t>(b)].pos.dist(v.ball.pos);
    return da != db ? da < db : a < b;
  });
  if (skills_.kickable(v) && order[0] == v.self)
    return skills_.hold_ball(v, 0.3);  // [FW] holdBall(0.3)
  // (order[0] is the taker closest to the ball: the framework's "closest teammate".)
  if (params_.takers > 2 && order[0] != v.self && order[1] != v.self)
    return looking(v, mark(v, memory), Look::ball);
  // A teammate has it (it is the player closest to the ball, within kicking distance):
  // don't mess with it, face the ball.
  int closest = -1;
  double closest_dist = 1e300;
  for (int id = 0; id < params_.num_players(); ++id) {
    const double d = v.players[static_cast<std::size_t>(id)].pos.dist(v.ball.pos);
    if (d < closest_dist) {
      closest_dist = d;
      closest = id;
    }
  }
  if (closest >= params_.keepers && closest != v.self &&
      closest_dist < params_.server.kickable_distance()) {
    // [UvA] turnBodyToObject(ball)
    return looking(v, skills_.turn_to_point(v, skills_.ball_after(v, 1)), Look::body);
  }
  return looking(v, skills_.intercept(v, memory), Look::ball);
}

Command Behaviours::mark(const View& v, SkillMemory& memory) const {
  // The keeper nearest the ball holds it; mark the other keeper with the fewest takers in
  // the cone from the holder to it, 4 m from it towards the ball (AB05's BlockPass).
  int holder = 0;
  double best = 1e300;
  for (int k = 0; k < params_.keepers; ++k) {
    const double d = v.players[static_cast<std::size_t>(k)].pos.dist(v.ball.pos);
    if (d < best) {
      best = d;
      holder = k;
    }
  }
  int target = -1, fewest = 1 << 30;
  double target_dist = 1e300;
  for (int k = 0; k < params_.keepers; ++k) {
    if (k == holder) continue;
    const Vec2 kp = v.players[static_cast<std::size_t>(k)].pos;
    int count = 0;
    for (int t = 0; t < params_.takers; ++t) {
      const int id = params_.keepers + t;
      if (id != v.self && in_cone(v.ball.pos, kp, v.players[static_cast<std::size_t>(id)].pos))
        ++count;
    }
    const double d = kp.dist(v.pos);
    if (count < fewest || (count == fewest && d < target_dist)) {
      fewest = count;
      target = k;
      target_dist = d;
    }
  }
  if (target < 0) return skills_.intercept(v, memory);
  const Vec2 kp = v.players[static_cast<std::size_t>(target)].pos;
  const Vec2 spot = kp + (v.ball.pos - kp).with_norm(std::min(4.0, kp.dist(v.ball.pos)));
  if (v.pos.dist(spot) < 1.0) return skills_.turn_to_point(v, v.ball.pos);
  return skills_.move_to(v, spot);
}

}  // namespace testbed::keepaway
