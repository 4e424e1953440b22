#pragma once
// A recorded keepaway episode: one frame per cycle (the reset and after every cycle's
// movement), with what a renderer draws: positions, body directions, the ball, who holds
// it, kicks, passes and the takers' possession counter; with restricted vision also each
// player's neck and the view cone. JSON with a format version; loading validates every
// field. Positions in metres, angles in radians.
#include <string>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"

namespace testbed::keepaway {

struct PlayerPose {
  double x = 0.0, y = 0.0, angle = 0.0;
  double neck = 0.0;  // the head's angle to the body (restricted vision only)
};

struct KeepawayFrame {
  long cycle = 0;
  double ball_x = 0.0, ball_y = 0.0;
  std::vector<PlayerPose> players;   // keepers, then takers
  int holder = -1;                   // keeper within kickable distance of the ball, else -1
  int counter = 0;                   // the referee's turnover counter
  std::vector<int> kickers;          // players whose kick took effect this cycle
  int pass_from = -1, pass_to = -1;  // a pass decided this cycle
};

struct KeepawayTrajectory {
  double length = 20.0, width = 20.0;
  int keepers = 3, takers = 2;
  double player_radius = 0.3, ball_radius = 0.085;
  std::string profile, policy, end_cause;
  double duration_s = 0.0;
  // The players' view cone, full width in degrees, and close range (m): written only when
  // the cone is under 360 degrees (the benchmark's files have neither, nor necks).
  double view_cone_deg = 360.0, visible_distance = 3.0;
  bool restricted() const { return view_cone_deg < 360.0; }
  std::vector<KeepawayFrame> frames;
};

Json to_json(const KeepawayTrajectory& t);
KeepawayTrajectory keepaway_trajectory_from_json(const Json& doc, std::string_view source);

}  // namespace testbed::keepaway
