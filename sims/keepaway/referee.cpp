#include "sims/keepaway/referee.hpp"

#include <cmath>

namespace testbed::keepaway {

std::string_view end_cause_name(EndCause c) {
  switch (c) {
    case EndCause::none: return "running";
    case EndCause::out: return "out";
    case EndCause::taken: return "taken";
    case EndCause::limit: return "limit";
  }
  return "?";
}

EndCause Referee::analyse(const World& world) {
  const Vec2 b = world.ball().pos;
  // Inside iff strictly within the half-lengths ([RS] ballInKeepawayArea).
  if (!(std::abs(b.x) < params_.length / 2.0 && std::abs(b.y) < params_.width / 2.0)) return EndCause::out;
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
