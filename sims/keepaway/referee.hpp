#pragma once
// The keepaway referee ([RS] KeepawayRef::analyse, spec section 4), run after movement
// every cycle: out first, then taken, then the turnover counter update.
#include <string_view>

#include "sims/keepaway/world.hpp"

namespace testbed::keepaway {

enum class EndCause { none, out, taken, limit };
std::string_view end_cause_name(EndCause c);

// rcssserver's drop-ball rule, which runs before the keepaway referee every cycle
// ([RS] BallStuckRef::analyse, Referee::awardDropBall, clearPlayersFromBall): when the
// ball has stayed within ball_stuck_area of where it was for drop_ball_time cycles, it is
// stopped where it lies and every player within kick_off_clear_distance + player_size
// of it is put on that circle (velocity zero, body direction kept, on the line from the
// ball), and overlaps are resolved. The server keeps its count across keepaway's resets
// (resetField changes no play mode); whether ours does is the episode's choice
// (KeepawayEpisode::set_server_session).
class DropBallReferee {
 public:
  explicit DropBallReferee(const Params& params) : params_(params) {}
  // Nothing counted: the rule starts from where the ball is now.
  void reset(const World& world);
  // Returns true when it dropped the ball this cycle.
  bool analyse(World& world);
  // The drop itself: the ball at rest where it lies, every player cleared from it.
  static void drop_ball(World& world, const ServerParams& s);

 private:
  Params params_;
  Vec2 last_ball_;
  int counter_ = 0;
};

class Referee {
 public:
  explicit Referee(const Params& params) : params_(params) {}
  void reset() { counter_ = 0; }
  EndCause analyse(const World& world);
  int counter() const { return counter_; }

 private:
  Params params_;
  int counter_ = 0;
};

}  // namespace testbed::keepaway
