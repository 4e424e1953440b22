#pragma once
// The fixed behaviours of keepers and takers ([FW] KeepawayPlayer.cc, spec section 6),
// each a function of the player's own view that returns its one command for the cycle.
#include "sims/keepaway/command.hpp"
#include "sims/keepaway/skills.hpp"

namespace testbed::keepaway {

class Behaviours {
 public:
  explicit Behaviours(const Params& params) : params_(params), skills_(params) {}

  const Skills& skills() const { return skills_; }

  // The ball belief is too old: search (both roles), the neck in line with the body.
  bool ball_lost(const View& v) const { return v.confidence(v.ball) < kBallConfidenceThreshold; }
  Command search(const View& v, SkillMemory& memory) const;
  // A keeper may compute its state: every belief fresh enough, and the player it believes
  // closest to the ball is a keeper.
  bool state_computable(const View& v) const;

  // Keeper with the ball: action 0 = HoldBall, a >= 1 = pass to the a-th nearest teammate.
  Command keeper_with_ball(const View& v, int action) const;
  // Keeper without the ball: GoToBall if it believes it is the fastest teammate, looking at
  // the ball, else GetOpen, looking at the region's centre.
  Command keeper_without_ball(const View& v, SkillMemory& memory) const;
  // GetOpen towards the best candidate point for a pass from `pass_from`.
  Command get_open(const View& v, Vec2 pass_from) const;
  Vec2 get_open_point(const View& v, Vec2 pass_from) const;

  Command taker(const View& v, SkillMemory& memory) const;

 private:
  // Where the framework's players turn their necks ([FW] KeepawayPlayer.cc); the holder
  // sends no turn_neck. Only with restricted vision: at 360 degrees the neck moves nothing
  // but the frame directions are rounded in.
  enum class Look { ball, centre, body };
  Command looking(const View& v, const Command& body, Look look) const;

  Command mark(const View& v, SkillMemory& memory) const;

  Params params_;
  Skills skills_;
};

}  // namespace testbed::keepaway
