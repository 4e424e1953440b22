#include "sims/keepaway/server_params.hpp"

namespace testbed::keepaway {

std::string_view profile_name(Profile p) { return p == Profile::v19 ? "v19" : "classic"; }

ServerParams ServerParams::for_profile(Profile p) {
  ServerParams s;  // v19 defaults (rcssserver 19.0.0 serverparam.cpp)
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
