#pragma once
// The soccer server's physical parameters in its own units (metres, cycles of 100 ms,
// m/cycle, degrees), for the server versions of specs/keepaway.md section 3.2. These are
// the only place server units appear; everything the task exposes is SI.
//
// Profiles: v19 is rcssserver 19.0.0's defaults; v15 is rcssserver 15.1 (seed 000's
// server), which differs from v19 in nothing these agents touch but the dash (NEWS
// 17.0.0: min_dash_power -100 -> 0); classic is the keepaway era (<= v11).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include "sims/keepaway/vec2.hpp"

namespace testbed::keepaway {

enum class Profile { v19, v15, classic };
std::string_view profile_name(Profile p);
// Reads a profile name; nullopt when it is none of "v19", "v15", "classic".
std::optional<Profile> profile_from_name(std::string_view name);

enum class MovementNoise { polar, per_axis };

struct ServerParams {
  double player_size = 0.3;      // radius, m
  double ball_size = 0.085;      // radius, m
  double kickable_margin = 0.7;  // m
  double player_decay = 0.4;
  double ball_decay = 0.94;
  double dash_power_rate = 0.006;
  double player_accel_max = 1.0;
  double player_speed_max = 1.05;  // v19 (13.0); classic 1.2 (8.05)
  double kick_power_rate = 0.027;
  double ball_accel_max = 2.7;
  double ball_speed_max = 3.0;  // v19 (12.0); classic 2.7
  double inertia_moment = 5.0;
  double player_rand = 0.1;
  double ball_rand = 0.05;
  MovementNoise movement_noise = MovementNoise::polar;  // v19 (12.0); classic per-axis
  double kick_rand = 0.1;                               // v19 (12.0); classic 0
  double max_power = 100.0;
  // server::minpower, which the server announces and the agents' own models use
  // (UvA ServerSettings reads it); the dash itself is clamped by min_dash_power.
  double min_power = -100.0;
  // server::min_dash_power: the server clamps a dash's power into [this, max_power].
  // 0 since rcssserver 17 (a (dash -100) then does nothing), -100 before.
  double min_dash_power = 0.0;
  double max_moment = 180.0;
  double min_moment = -180.0;
  // The neck: turn_neck adds its moment, clamped to [min, max]_neck_moment, to the neck
  // angle (relative to the body), which stays within [min, max]_neck_angle.
  double max_neck_moment = 180.0;
  double min_neck_moment = -180.0;
  double max_neck_angle = 90.0;
  double min_neck_angle = -90.0;
  int turnover_cycles = 4;  // since 10.0.4; classic 5
  // The drop-ball rule ([RS] BallStuckRef): after drop_ball_time cycles in which the ball
  // stays within ball_stuck_area of where it was, a drop ball clears every player from
  // within kick_off_clear_distance of it.
  double ball_stuck_area = 3.0;           // m
  int drop_ball_time = 100;               // cycles
  double kick_off_clear_distance = 9.15;  // m, the centre circle's radius
  // Effort stays 1: the keepaway scripts set stamina_inc_max 3500, so nobody tires.
  double effort = 1.0;

  double kickable_distance() const { return player_size + ball_size + kickable_margin; }  // 1.085 m

  static ServerParams for_profile(Profile p);
};

// Where the ball sits relative to a kicker, as the kick formulas use it (rcssserver
// player.cpp, spec section 3.3): its direction off the body (degrees, unsigned) and its
// distance beyond touching; `rate` is the effective kick power rate (accel per power).
// The distance is not clamped at 0: a ball overlapping its kicker (a collision's
// separation and the next move leave it up to a few centimetres inside) gets a slightly
// stronger kick, in Player::kick as in the framework's getActualKickPowerRate (found in a
// full-precision server log, issue 36: 9e-5 m/cycle off with the clamp).
struct KickGeometry {
  double dir_diff = 0.0;
  double dist_diff = 0.0;
  double rate = 0.0;
};

inline KickGeometry kick_geometry(const ServerParams& s, Vec2 ball_rel, double body_deg) {
  KickGeometry k;
  k.dir_diff = std::abs(norm_deg(ball_rel.dir_deg() - body_deg));
  k.dist_diff = ball_rel.norm() - s.player_size - s.ball_size;
  k.rate = s.kick_power_rate *
           (1.0 - 0.25 * k.dir_diff / 180.0 - 0.25 * k.dist_diff / s.kickable_margin);
  return k;
}

// Acceleration (m/cycle^2, signed along the body) of a dash with an already clamped power.
inline double dash_acceleration(const ServerParams& s, double power) {
  // Where the clamp lets a negative power through, it pushes backwards at the full rate:
  // rcssserver takes back_dash_rate from the dash *direction* argument only (leg.cpp
  // calcDashAccel, and Player::dash before v19: the rate is 1 at direction 0), and a plain
  // (dash -P) has direction 0; it only costs double stamina. These agents never give a
  // direction, so back_dash_rate (0.6 before v17, 0.7 since) never acts here.
  return s.effort * power * s.dash_power_rate;
}

}  // namespace testbed::keepaway
