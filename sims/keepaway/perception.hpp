#pragma once
// What each player believes about the world (spec section 3.5). In `full` perception a
// player's view is the true state every cycle, read by the world model's rule that a
// ball at an opponent's feet stands still. In `noisy` perception every player keeps a
// world model in the style of the framework's (UvA Trilearn) agents:
//  - every cycle begins with a prediction ([UvA] updateAgentAndBallAfterSense): the
//    server's decays, our own kick, a ball next to an opponent stopped, a bounce off our
//    own body read from the body sense; teammates roll out, opponents move as UvA moves
//    them;
//  - visual information arrives every 150 ms (on 2 cycles out of 3, with a per-player
//    phase), 360 degrees wide, quantised as the server quantises it: distances as
//    round_0.1(exp(round_0.1(ln d))), directions to 1 degree, the relative distance
//    change to 0.02 (times the reported distance) and the angular one to 0.1
//    degree/cycle, body directions to 1 degree; velocities and body directions only
//    within unum_far_length (20 m) for players; the ball's velocity is then read as
//    [UvA] calculateStateBall reads it;
//  - teammates' say messages (their ball and nearest-taker beliefs) are heard a cycle
//    later, at most one per cycle (hear capacity 1), and replace older beliefs;
//  - confidence in a belief falls by 0.01 per cycle since its information was current;
//    below 0.9 for the ball the player searches for it.
// Simplifications, documented in the README: a player knows its own position, velocity
// and body direction exactly, always knows which player it sees and always gets the
// ball's velocity.
#include <array>

#include "core/rng.hpp"
#include "sims/keepaway/command.hpp"
#include "sims/keepaway/params.hpp"
#include "sims/keepaway/vec2.hpp"

namespace testbed::keepaway {

class World;

inline constexpr double kConfidenceDecay = 0.01;         // per cycle [FW/UvA WorldModel]
inline constexpr double kBallConfidenceThreshold = 0.9;  // spec section 3.5
// [UvA] PlayerSettings player confidence threshold: beliefs below it are too old to use.
inline constexpr double kPlayerConfidenceThreshold = 0.88;
inline constexpr double kUnumFarLength = 20.0;    // m, rcssserver unum_far_length
inline constexpr double kPenaltyX = 52.5 - 16.5;  // m, [RS] half pitch less penalty area

struct Belief {
  Vec2 pos, vel;
  double body_deg = 0.0;
  long time = -1000000;  // cycle the information describes
};

struct View {
  int self = 0;
  long now = 0;
  Vec2 pos, vel;  // own, exact
  double body_deg = 0.0;
  Belief ball;
  std::array<Belief, kMaxPlayers> players{};

  double confidence(const Belief& b) const {
    return std::max(0.0, 1.0 - kConfidenceDecay * static_cast<double>(now - b.time));
  }
};

// A teammate's say message: its ball belief and its nearest-taker belief.
struct Message {
  long time = -1;  // cycle it was said
  int speaker = -1;
  Belief ball;
  int taker = -1;
  Belief taker_belief;
};

class WorldModel {
 public:
  // Starts an episode: nothing known, see phase in {0, 1, 2}.
  void reset(int self, int see_phase);
  // Start of a cycle: body sense, then a see (if this cycle has one) or a prediction.
  void sense(const World& truth, long cycle, const Params& params);
  // The body command this player sent this cycle: a kick changes what it expects of the
  // ball next cycle, as the framework's world model predicts the effect of its own
  // commands ([UvA] predictBallInfoAfterCommand).
  void act(const Command& c, const Params& params);
  // A teammate's message said at m.time, heard now.
  void hear(const Message& m, const Params& params);
  // What this player says this cycle: its ball belief and its nearest taker's.
  Message say(const Params& params) const;
  const View& view() const { return view_; }

 private:
  void see(const World& truth, const Params& params);
  // The ball's belief after a see, from what the see reports.
  Belief see_ball(Belief seen, Vec2 predicted_vel, double ball_rand, const Params& params) const;
  void predict(const Params& params);
  void predict_players(const Params& params);
  // Whether the body sense shows that we ran into the ball last cycle.
  bool collided_with_ball(const Params& params) const;

  View view_;
  int see_phase_ = 0;
  Vec2 own_kick_;        // acceleration our last kick gave the ball, by our own estimate
  bool kicked_ = false;  // our last command was a kick
  Vec2 own_vel_;         // the velocity our last command should leave us with
};

// Fills `view` with the true state.
void true_view(const World& truth, int self, long cycle, View& view);

// [UvA] calculateStateBall, updateDynamicObjectForNextCycle: the ball is taken to stand
// still, whatever its velocity, when an opponent of v's player (believed with player
// confidence) can kick it (and, with unless_mine, the player cannot): a ball at an
// opponent's feet goes where the opponent kicks it next.
bool opponent_controls_ball(const View& v, Vec2 ball, const Params& params, bool unless_mine);

// Full perception: the true state, read by the world model's rule above (the other rules
// of a see are void with exact information). Without it, takers facing a holder chase
// the true velocity of each side switch and can circle the holder for ever.
void full_view(const World& truth, int self, long cycle, View& view);

// The server's quantisation of a distance (quantize_step 0.1 for moving objects).
double quantise_distance(double d);

}  // namespace testbed::keepaway
