#pragma once
// Our see model against rcssserver's see messages, message by message (issue 37): for every
// see a diagnostic reference player logged (see_log.hpp), what our model sends from the
// game log's state of that cycle (the receiver's place, body and neck, every other object's
// place) is compared with what the server sent: the set of objects and their kinds (in the
// cone, "close", unseen), and their quantised distances and directions.
//  - Tolerances come from the quantisation alone: the server rounds a distance through
//    its log steps to 0.1 m and a direction to the degree, and so do we, so the sent values
//    must be ours exactly, but for what the game log's own rounding (1e-4 m, 1e-3 degree)
//    leaves open: an object within that rounding of a rounding boundary, the cone's edge or
//    visible_distance may go either way (counted as ambiguous, not judged).
//  - Players the server sends without their number (beyond unum_far_length, at random) or
//    under their close name are matched to the players the model sends alike.
//  - The timing: at normal width every player is sent a see on exactly two cycles of each
//    three ([RS] 4 visual ticks of 37.5 ms; vision.hpp), the same two all run long.
#include <string>
#include <vector>

#include "sims/keepaway/rcss_log.hpp"
#include "sims/keepaway/see_log.hpp"
#include "sims/keepaway/vision.hpp"

namespace testbed::keepaway {

struct SeeCheck {
  long messages = 0;       // sees compared
  long before_play = 0;    // sees of cycle 0, before kick-off (not compared)
  long without_show = 0;   // sees of a cycle the game log has no show of (not compared)
  long objects = 0;        // objects judged (sent by the server, the model, or both)
  long ambiguous = 0;      // objects whose kind the log's rounding leaves open (not judged)
  long set_violations = 0; // an object sent by one and not the other, or as another kind
  long distances = 0, distance_violations = 0;
  long directions = 0, direction_violations = 0;
  long anonymous_near = 0;  // a player sent without its number within unum_far_length
  long receivers = 0;
  long timing_violations = 0;  // sees missing from, or extra to, a receiver's two cycles of three
  std::vector<std::string> examples;  // the first violations, described
  long violations() const {
    return set_violations + distance_violations + direction_violations + anonymous_near +
           timing_violations;
  }
};

// `sees`: one receiver's or many; the game log's players as rcss::Show holds them.
SeeCheck check_sees(const rcss::GameLog& game, const std::vector<rcss::LoggedSee>& sees,
                    const VisionParams& vision);

}  // namespace testbed::keepaway
