#include "sims/keepaway/referee.hpp"

#include <cmath>

namespace testbed::keepaway {

std::string_view end_cause_name(EndCause c) {
  switch (c) {
    case EndCause::none:
      return "running";
    case EndCause::out:
      return "out";
    case EndCause::taken:
      return "taken";
    case EndCause::limit:
      return "limit";
  }
  return "?";
}

void DropBallReferee::reset(const World& world) {
  last_ball_ = world.ball().pos;
  counter_ = 0;
}

bool DropBallReferee::analyse(World& world) {
  const ServerParams& s = params_.server;
  const Vec2 ball = world.ball().pos;
  if (ball.dist2(last_ball_) > s.ball_stuck_area * s.ball_stuck_area) {
    last_ball_ = ball;
    counter_ = 0;
    return false;
  }
  if (++counter_ < s.drop_ball_time) return false;
  last_ball_ = ball;
  counter_ = 0;
  drop_ball(world, s);
  return true;
}

void DropBallReferee::drop_ball(World& world, const ServerParams& s) {
  const Vec2 ball = world.ball().pos;
  world.place_ball(ball);
  const double clear = s.kick_off_clear_distance + s.player_size;
  // [RS] clearPlayersFromBall: up to 10 rounds of moving whoever is inside the circle to
  // its edge (1e-5 beyond), each round followed by the overlap rule.
  for (int round = 0; round < 10; ++round) {
    bool moved = false;
    for (int id = 0; id < world.num_players(); ++id) {
      const Player& p = world.player(id);
      if (p.pos.dist(ball) > clear) continue;
      Vec2 away = p.pos - ball;
      if (away.x == 0.0 && away.y == 0.0) away = Vec2{1e-10, 1e-10};  // [RS] CArea::nearestEdge
      world.place_player(id, ball + away.with_norm(clear + 1e-5), p.body_deg);
      moved = true;
    }
    if (!moved) break;
    world.resolve_collisions();
  }
}

EndCause Referee::analyse(const World& world) {
  const Vec2 b = world.ball().pos;
  // Inside iff strictly within the half-lengths ([RS] ballInKeepawayArea).
  if (!(std::abs(b.x) < params_.length / 2.0 && std::abs(b.y) < params_.width / 2.0))
    return EndCause::out;
  if (counter_ >= params_.server.turnover_cycles) return EndCause::taken;
  const double reach = params_.server.kickable_distance();
  bool taker_near = false, keeper_near = false;
  for (int id = 0; id < world.num_players(); ++id) {
    if (world.player(id).pos.dist(b) > reach) continue;
    (world.is_keeper(id) ? keeper_near : taker_near) = true;
  }
  // A taker near the ball counts even when a keeper is near too; keeper-only control
  // clears the counter; nobody near leaves it as it is.
  if (taker_near) {
    ++counter_;
  } else if (keeper_near) {
    counter_ = 0;
  }
  return EndCause::none;
}

}  // namespace testbed::keepaway
