#pragma once
// Our keepaway episodes written as rcssserver would log them: a game log (ka.rcg, version
// 5, one show per cycle with continuous server times, the command counters of the
// executed dash, turn and kick commands) and the keepaway episode log (ka.kwy), so that
// rcssmonitor's log player and the reference's compare.py read them as they read the
// server's. As the server does, the show of the cycle an episode ends in is the next
// episode's reset (the last episode's own last frame closes the file). Each player's
// neck and view mode ("(v h 90)": quality and the cone's width in degrees) are the
// server's fields.
#include <filesystem>
#include <vector>

#include "sims/keepaway/params.hpp"
#include "sims/keepaway/vec2.hpp"

namespace testbed::keepaway {

struct ServerFrame {
  struct Body {
    Vec2 pos, vel;
    double body_deg = 0.0;
    double neck_deg = 0.0;  // relative to the body
    unsigned flags = 0x1;  // rcssserver state flags: STAND 0x1, KICK 0x2, BALL_COLLIDE 0x400,
                           // PLAYER_COLLIDE 0x800
    // executed commands since the episode's start
    long kicks = 0, dashes = 0, turns = 0, turn_necks = 0;
  };
  Vec2 ball_pos, ball_vel;
  std::vector<Body> players;  // keepers, then takers
};

struct ServerEpisode {
  std::vector<ServerFrame> frames;  // the reset, then one per cycle
  bool out = false;                 // ended out of bounds (else taken)
};

// Writes DIR/ka.rcg and DIR/ka.kwy atomically (DIR is created); episodes must be complete
// (ended by the referee: out or taken).
void write_rcssserver_logs(const std::filesystem::path& dir, const Params& params,
                           const std::vector<ServerEpisode>& episodes);

}  // namespace testbed::keepaway
