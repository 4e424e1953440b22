#pragma once
// What each player believes about the world (spec section 3.5). In `full` perception a
// player's view is the true state every cycle, read by the world model's rule that a
// ball at an opponent's feet stands still. In `noisy` perception every player keeps a
// world model in the style of the framework's (UvA Trilearn) agents:
//  - every cycle begins with a prediction ([UvA] updateAgentAndBallAfterSense): the
//    server's decays, our own kick, a ball next to an opponent stopped, a bounce off our
//    own body read from the body sense; teammates roll out, opponents move as UvA moves
//    them;
//  - visual information arrives every 150 ms as the server's synchronous timer sends it
//    (SeeSchedule: on 2 cycles out of 3, before the decision; the view mode changes the
//    interval), 360 degrees wide, or restricted to the server's view cone around the head
//    with the close-range sense (vision.hpp), quantised as the server quantises it, in the
//    head's frame: distances as round_0.1(exp(round_0.1(ln d))), directions to 1 degree, the
//    relative distance change to 0.02 (times the reported distance) and the angular one to 0.1
//    degree/cycle, body directions to 1 degree; beyond unum_far_length (20 m) velocities
//    (and players' body directions) are left out as often as the server leaves them
//    out; the ball's velocity is then read as [UvA] calculateStateBall reads it;
//  - our own body direction comes from the see; between sees it is the last one turned
//    as we commanded (the body sense does not report it), so turn noise misleads us;
//  - teammates' say messages (their ball and nearest-taker beliefs) are heard a cycle
//    later, at most one per cycle (hear capacity 1), and replace older beliefs;
//  - confidence in a belief falls by 0.01 per cycle since its information was current;
//    below 0.9 for the ball the player searches for it.
//  - our own velocity is the body sense's (quantised speed and direction), and between
//    sees our position moves on by the distance it says we travelled;
//  - with restricted vision, what a see leaves out stays as predicted, and what the model
//    expected in view but was not seen is dropped or moved out of view as UvA's removeGhosts
//    does (it takes the cone to be 90 degrees whatever visible_angle is).
// Simplifications, documented in docs/keepaway.md: at a see a player knows its own
// position and body direction exactly (the framework's particle filter on some 50 flags
// gets within centimetres; its body direction is 1 degree off in a quarter of its sees), and a
// player the server sends without its number is taken to be the one it is (the framework matches it
// to the nearest belief).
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
inline constexpr double kUnumFarLength = 20.0;     // m, rcssserver unum_far_length
inline constexpr double kUnumTooFarLength = 40.0;  // m, rcssserver unum_too_far_length
inline constexpr double kPenaltyX = 52.5 - 16.5;   // m, [RS] half pitch less penalty area

struct Belief {
  Vec2 pos, vel;
  double body_deg = 0.0;
  long time = -1000000;  // cycle the information describes
  // Another player as last seen, before predictions moved pos and vel on ([UvA]
  // getGlobalPositionLastSee, getGlobalVelocityLastSee), and the cycle its velocity and
  // body were last seen ([UvA] getTimeChangeInformation): the framework estimates a
  // teammate's cycles to the ball from there.
  Vec2 seen_pos, seen_vel;
  long motion_time = -1000000;

  // Seen at `time` whole: position, velocity and body.
  static Belief seen(Vec2 pos, Vec2 vel, double body_deg, long time) {
    return {pos, vel, body_deg, time, pos, vel, time};
  }
};

struct View {
  int self = 0;
  long now = 0;
  Vec2 pos, vel;  // own, exact
  double body_deg = 0.0;
  double neck_deg = 0.0;  // own neck, relative to the body (the body sense reports it)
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

// A say message as the framework makes it under restricted vision ([FW] KeepawayPlayer::
// makeSayMessage, SayMsgTypes): the ball, when the speaker has just seen it well or is
// kicking it away; the nearest opponent it saw this cycle within visible_distance.
// Positions and velocities as the 10 characters carry them (one of 73 characters each:
// 1.45 m in x, 0.93 m in y, 0.074 m/cycle).
struct SayMessage {
  long time = -1;  // cycle said (the teammates process it at their next update)
  int speaker = -1;
  bool has_ball = false;
  Vec2 ball_pos, ball_vel;
  int ball_cycles = 1;  // [FW] cycleno: 1 = as believed now, 0 = as after our kick
  int opponent = -1;
  Vec2 opponent_pos;
};

// When a player's visual information arrives. [RS] SyncTimer::run (synch mode, the
// framework's synch_offset of 80 ms): within each 300 ms window the server steps at 0,
// 100 and 200 ms, sends visuals on the 10 ms tick at or after each 37.5 ms mark (40, 80,
// 120, 150, 190, 230, 270, 300) and asks for commands at 80, 180 and 280 ms. Each player
// gets a see on every `interval`-th of those ticks (4, 150 ms, at normal width and high
// quality), counted from when it connected; in synch mode the server reads its clients
// only while it waits at a think (Stadium::doSendThink), so that count starts at a think.
// At normal width every player then sees on two cycles of three, before its decision, as
// all 36 players of the reference's logged runs do (docs/keepaway.md).
struct SeeSchedule {
  // `start_think` in {0, 1, 2}: the think (80, 180 or 280 ms) it connected at;
  // `interval` in {1, 2, 4, 8} ticks; `rotation`: the window's cycle the episode starts in.
  static SeeSchedule synch(int start_think, int interval = 4, int rotation = 0);
  std::array<bool, 3> by_cycle{true, true, false};  // a see before the decision
  int rotation = 0;
  bool sees(long cycle) const { return by_cycle[static_cast<std::size_t>((cycle + rotation) % 3)]; }
};

class WorldModel {
 public:
  // Starts an episode: nothing known.
  void reset(int self, SeeSchedule schedule, Rng rng);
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
  // Under restricted vision, the framework's say and hear rules (say.cpp): what this
  // player says after sending `c` (act() first), and a teammate's message of last cycle,
  // heard at this cycle's update after the see ([UvA] updateAll).
  SayMessage say_as_framework(const Command& c, const Params& params) const;
  void hear_as_framework(const SayMessage& m, const Params& params);
  const View& view() const { return view_; }

 private:
  void see(const World& truth, const Params& params);
  // [UvA] removeGhosts, after a see that left out objects the model expected in view.
  void remove_ghosts(const std::array<bool, kMaxPlayers>& seen, bool ball_seen,
                     const Params& params);
  // Our own slot among the players: what we believe of our own state, as of now.
  void store_own_belief();
  // The ball's belief after a see, from what the see reports.
  Belief see_ball(Belief seen, Vec2 predicted_vel, bool with_velocity, double ball_rand,
                  const Params& params) const;
  // The velocity of a ball seen close by without change information, from two seen
  // positions, or `predicted` when they do not give one.
  Vec2 velocity_from_positions(Vec2 seen_pos, Vec2 predicted, const Params& params) const;
  void predict(const Params& params);
  void predict_players(const Params& params);
  // Whether the body sense shows that we ran into something last cycle, and whether it
  // was the ball (nearer than every player we believe in).
  bool collision_sensed(const Params& params) const;
  bool ball_nearer_than_players(const Params& params) const;

  View view_;
  SeeSchedule schedule_;
  Rng rng_{0};               // what the server leaves out of sees of far objects
  Vec2 own_kick_;            // acceleration our last kick gave the ball, by our own estimate
  bool kicked_ = false;      // our last command was a kick
  Vec2 own_vel_;             // the velocity our last command should leave us with
  Vec2 own_step_;            // how far it should move us
  double turned_deg_ = 0.0;  // how far our last command turns us, by our own estimate
  bool body_known_ = false;  // whether we have had a body direction yet this episode
  // For a ball felt close without its velocity ([UvA] calculateStateBall): where the last
  // see that showed it placed it, and when; how far that see moved us off our prediction;
  // whether the body sense showed a collision this cycle, and when it last did.
  Vec2 ball_seen_pos_;
  long ball_seen_time_ = -1000000;
  Vec2 see_correction_;
  bool collided_ = false;
  long last_collision_ = -1000000;
};

// Fills `view` with the true state.
void true_view(const World& truth, int self, long cycle, View& view);

// [UvA] calculateStateBall, updateDynamicObjectForNextCycle: the ball is taken to stand
// still, whatever its velocity, when an opponent of v's player (believed with player
// confidence) can kick it (and, with unless_mine, the player cannot): a ball at an
// opponent's feet goes where the opponent kicks it next.
bool opponent_controls_ball(const View& v, Vec2 ball, const Params& params, bool unless_mine);

// [UvA] getClosestInSetTo(OBJECT_SET_OPPONENTS, p): the opponent of v's player nearest to p
// among those believed with player confidence (id -1 when there is none).
struct NearestOpponent {
  int id = -1;
  double dist = 1e300;
};
NearestOpponent nearest_opponent(const View& v, Vec2 p, const Params& params);

// Full perception: the true state, read by the world model's rule above (the other rules
// of a see are void with exact information). Without it, takers facing a holder chase
// the true velocity of each side switch and can circle the holder for ever.
void full_view(const World& truth, int self, long cycle, View& view);

// The server's quantisation of a distance (quantize_step 0.1 for moving objects).
double quantise_distance(double d);

}  // namespace testbed::keepaway
