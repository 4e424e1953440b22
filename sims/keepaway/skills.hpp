#pragma once
// Low-level skills of the framework's players ([FW] BasicPlayer, after UvA Trilearn),
// computed from a player's own view: predictions of the ball and of running times, and
// the commands that turn, move, intercept, hold and kick.
#include <optional>

#include "sims/keepaway/command.hpp"
#include "sims/keepaway/params.hpp"
#include "sims/keepaway/perception.hpp"

namespace testbed::keepaway {

// Turn first when the target is more than this far off the body direction
// ([FW] PlayerSettings "when to turn" angle; spec section 6 GetOpen).
inline constexpr double kWhenToTurnDeg = 7.0;
// Ball predictions look this far ahead ([UvA] PlayerSettings player_when_to_intercept;
// spec section 6: fastest teammate, <= 30 cycles).
inline constexpr int kPredictionCycles = 30;
// [UvA] PlayerSettings player_when_to_kick: a kick worth making reaches this fraction of
// the maximum ball acceleration (spec section 6).
inline constexpr double kWhenToKick = 0.85;
// [UvA] kickBallCloseToBody's default kick ratio: the ball put kickable_margin * 0.16
// beyond the touching distance.
inline constexpr double kCloseKickRatio = 0.16;
// Spec section 6: a taker closer than this to the ball makes the holder hide it.
inline constexpr double kHoldOpponentRadius = 5.0;

// What a player's skills remember from one cycle to the next: its last interception, so
// that it keeps heading for the same point rather than turning after every small change of
// the prediction ([FW] WorldModel::predictCommandToInterceptBall's "old interception
// point"), and its search for the ball ([UvA] searchBall's static time, side and command).
struct SkillMemory {
  Vec2 point;
  long time = -100;  // cycle of the last interception
  long search_time = -100;  // cycle of the last search
  int search_sign = 1;      // which way it turns: +1 anticlockwise
  Command search;           // the last search's command
};

// A player's predicted body state, for simulating its own moves.
struct BodyState {
  Vec2 pos, vel;
  double body_deg = 0.0;
  Vec2 body;  // unit vector of body_deg, kept with it (predictions use it every step)
  BodyState(Vec2 p, Vec2 v, double deg)
      : pos(p), vel(v), body_deg(deg), body(Vec2::polar(1.0, deg)) {}
};

class Skills {
 public:
  explicit Skills(const Params& params);

  // Where the view expects the ball after n cycles of free motion.
  Vec2 ball_after(const View& v, int n) const;

  struct Interception {
    int player = -1;  // who gets there first
    int cycles = kPredictionCycles;
    Vec2 point;  // where the ball is then
  };
  // The first of players [first, last) to reach the ball, by the view's beliefs: each
  // counted as a turn when the ball is more than 7 degrees off its body, then dashing
  // from rest.
  Interception fastest_to_ball(const View& v, int first, int last) const;
  // [UvA] createInterceptFeatures' fastest teammate to the ball (the viewer included):
  // along the ball's path, the first cycle n by which some teammate believed with player
  // confidence reaches its point (cycles_to_point <= n), the lowest count winning; when an
  // opponent is there first, the teammate fastest to that point. -1 when none within 30
  // cycles.
  int fastest_teammate(const View& v) const;
  // [UvA] predictNrCyclesToObject(player, ball) for another player `id`, as the
  // framework's keepers estimate when the fastest teammate will have the ball (where they
  // get open from): the first ball position it can reach, by cycles_to_point; 100 when
  // none within 30 cycles, 101 beyond 40 m or for no player (id -1).
  int cycles_to_ball(const View& v, int id) const;
  // [UvA] predictNrCyclesToPoint: another player from where it was last seen, the turns
  // moveToPos would make, then dashing at full power (cycles_for_distance); the viewer
  // itself from its own state, simulating its moves.
  int cycles_to_point(const View& v, int id, Vec2 target) const;

  Command turn_to_angle(const View& v, double abs_deg) const;
  Command turn_to_point(const View& v, Vec2 p) const;
  // [UvA] moveToPos: dash if the target lies within 7 degrees of the body direction, else
  // turn towards it, or stop first when facing it would take more than two turns.
  Command move_to(const View& v, Vec2 target) const;
  Command intercept(const View& v, SkillMemory& memory) const;
  // Move so as to arrive at `target` in `cycles` cycles, turning only when it lies well
  // off the body line (or behind, farther than dist_back).
  Command move_to_in(const BodyState& b, Vec2 target, int cycles, double dist_back) const;
  // b after move_to_in's command, as predict_move would have it.
  void simulate_move_to_in(BodyState& b, Vec2 target, int cycles, double dist_back) const;
  // The server's effect of `c` on a player's body, without noise (prediction).
  void predict_move(BodyState& b, const Command& c) const;
  // [UvA] interceptClose: a command that gets the ball within reach in one or two cycles.
  std::optional<Command> intercept_close(const View& v) const;
  // [UvA] searchBall: a turn of 60 degrees (as turnBodyToPoint turns) towards the side the
  // ball was believed on when the last search is more than 3 cycles old, else the same way;
  // twice in a cycle, the same command.
  Command search(const View& v, SkillMemory& memory) const;
  // `body` with a turn_neck that faces `point` after it ([UvA] turnNeckToPoint; the
  // framework's turnNeckToObject aims at the object's place next cycle), or that lines the
  // neck up with the body ([UvA] alignNeckWithBody).
  Command turn_neck_to(const View& v, const Command& body, Vec2 point) const;
  Command align_neck(const View& v, const Command& body) const;

  // Keeps the ball at player_size + ball_size + margin_fraction * kickable_margin from the
  // body, on the far side of the nearest opponent within 5 m ([FW] holdBall).
  Command hold_ball(const View& v, double margin_fraction) const;
  // Kicks the ball to rest, next cycle, at player_size + ball_size + margin_fraction *
  // kickable_margin from the body in direction abs_deg.
  Command kick_ball_to_spot(const View& v, double abs_deg, double margin_fraction) const;
  // Kicks so the ball reaches `target` at `end_speed` m/cycle; when one kick cannot give
  // the speed, pulls the ball close to the body first (multi-kick pass).
  Command kick_to(const View& v, Vec2 target, double end_speed) const;
  // Speed a kick must give the ball to cover `dist` and arrive at `end_speed`.
  double kick_speed_to_travel(double dist, double end_speed) const;

  // Kick power rate of the view's ball position relative to the body (power -> accel).
  double kick_rate(const View& v) const;
  bool kickable(const View& v) const;

 private:
  bool is_opponent(const View& v, int id) const;
  // The goal the player's team attacks on the server's 105 m pitch, whose centre the
  // keepaway region shares: keepers play from the left (+x), takers from the right.
  Vec2 opponent_goal(const View& v) const;
  // The framework's agents reason in their own side's frame (UvA's WorldModel mirrors
  // every position for the team on the right: x -> -x, y -> -y), so a rule written as
  // "up the x axis" or "heading 0" means global +x for keepers and -x for takers.
  // `forward` is the unit vector of that own-frame +x axis, in global coordinates.
  Vec2 forward(const View& v) const;
  Command accelerate_ball_to(const View& v, Vec2 vel) const;
  // Dash power that covers the distance to `target` along the body in `cycles` cycles.
  double power_for_dash(const BodyState& b, Vec2 target, int cycles) const;
  std::optional<Command> collide_with_ball(const View& v) const;
  std::optional<Command> one_dash_intercept(const View& v) const;
  Command freeze_ball(const View& v) const;

  // Distance a player rolls in n cycles per unit of velocity: (1 - decay^n) / (1 - decay).
  double player_roll(int n) const {
    return player_roll_[static_cast<std::size_t>(std::min(n, 63))];
  }
  // Where a player drifts to without dashing, looking at most 4 cycles ahead (the
  // framework's predictPosAfterNrCycles(obj, min(n, 4))).
  Vec2 rolled_out(Vec2 pos, Vec2 vel, int cycles) const {
    return pos + vel * player_roll(std::min(cycles, 4));
  }
  Command turn_body(double body_deg, Vec2 vel, double abs_deg) const;
  // [UvA] predictNrCyclesForDistance: full-power dashes from `speed` along the body until
  // within kicking distance of a point `dist` away, the rest at the top speed reached.
  int cycles_for_distance(double dist, double speed) const;
  // Whether move_to_in turns (towards `to`, which it sets) rather than dashes.
  bool move_turns(const BodyState& b, Vec2 target, int cycles, double dist_back, Vec2& to) const;
  // Squared distance from its no-command path beyond which n commands cannot bring a
  // player within kicking reach (`excess`: its speed over the limit).
  double reach_bound(int n, double excess) const;

  Params params_;
  std::array<double, 64> run_distance_{};  // metres covered in n cycles of dashing from rest
  std::array<double, 64> reach_run2_{};    // (run_distance_ + reach for arriving)^2
  std::array<double, 64> player_roll_{};
  std::array<double, 64> ball_roll_{};  // the same for the ball
  std::array<double, 64> rolls_sum_{};  // sum of player_roll_[1..n]
};

}  // namespace testbed::keepaway
