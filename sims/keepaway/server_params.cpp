#include "sims/keepaway/server_params.hpp"

namespace testbed::keepaway {

std::string_view profile_name(Profile p) {
  switch (p) {
    case Profile::v19:
      return "v19";
    case Profile::v15:
      return "v15";
    case Profile::classic:
      return "classic";
  }
  return "v19";
}

std::optional<Profile> profile_from_name(std::string_view name) {
  for (Profile p : {Profile::v19, Profile::v15, Profile::classic})
    if (profile_name(p) == name) return p;
  return std::nullopt;
}

ServerParams ServerParams::for_profile(Profile p) {
  ServerParams s;  // v19 defaults (rcssserver 19.0.0 serverparam.cpp)
  if (p != Profile::v19) s.min_dash_power = -100.0;  // before rcssserver 17.0.0
  if (p == Profile::classic) {
    // The keepaway era (<= v11), spec section 3.2 and 4: every value that differs.
    s.player_speed_max = 1.2;
    s.ball_speed_max = 2.7;
    s.movement_noise = MovementNoise::per_axis;
    s.kick_rand = 0.0;
    s.turnover_cycles = 5;
  }
  return s;
}

}  // namespace testbed::keepaway
