#pragma once
// Parameters of a keepaway task: region, teams, server profile, noise sources, and the
// few behaviour constants the framework fixes.
#include "sims/keepaway/server_params.hpp"
#include "sims/keepaway/vision.hpp"

namespace testbed {
class ConfigReader;
}

namespace testbed::keepaway {

enum class Perception {
  noisy,  // spec section 3.5: quantised sees 2 cycles in 3, world models, say messages
  full,   // every player sees the true state every cycle
};

// Which keeper intercepts, and where the others get open for a pass from.
enum class InterceptModel {
  // Ours: a runner model (a turn when the ball is more than 7 degrees off the body, then
  // dashes from rest); the others get open from the ball's place when the runner gets there.
  runner,
  // The framework's (docs/keepaway.md, "Differences traced"): createInterceptFeatures and
  // predictNrCyclesToObject. Agrees with rcssserver per keeper cycle, but not yet at the
  // episode level, so it is not the default.
  framework,
};

struct NoiseParams {
  // Multipliers of the server's noise (1 = as the server, 0 = off).
  double movement = 1.0;  // player_rand, ball_rand
  double kick = 1.0;      // kick_rand
  double turn = 1.0;      // turn noise (player_rand on the moment)
  Perception perception = Perception::noisy;

  // Every source off and the true state perceived: a deterministic world.
  static constexpr NoiseParams off() { return {0.0, 0.0, 0.0, Perception::full}; }
};

inline constexpr int kMaxKeepers = 11;
inline constexpr int kMaxTakers = 11;
inline constexpr int kMaxPlayers = kMaxKeepers + kMaxTakers;

struct Params {
  double length = 20.0;  // m, region along x
  double width = 20.0;   // m, region along y
  int keepers = 3;
  int takers = 2;
  Profile profile = Profile::v19;
  ServerParams server = ServerParams::for_profile(Profile::v19);
  NoiseParams noise;
  // What the players see (360 degrees unless restricted) and their view mode; used by
  // noisy perception only (full perception sees everything every cycle).
  VisionParams vision;
  // [FW] BasicPlayer: built-in pass_end_speed 1.2 m/cycle (the shipped player.conf says
  // 1.7, but the scripts never load it; spec section 6).
  double pass_end_speed = 1.2;
  // Cap on an episode's length in cycles (reported as end cause "limit"); 0 = none, as
  // the server. The default, one simulated hour, is far beyond any baseline's episodes
  // but ends the rare deadlock (e.g. takers dithering against a holder with full-state
  // perception) instead of running forever.
  long max_cycles = 36000;
  InterceptModel intercept_model = InterceptModel::runner;

  int num_players() const { return keepers + takers; }
  // Players a and b play for different teams (keepers are 0 .. keepers - 1).
  bool opponents(int a, int b) const { return (a < keepers) != (b < keepers); }
  int num_state_vars() const { return 4 * keepers + 2 * takers - 3; }
  int num_end_state_vars() const { return 2 * keepers - 1; }

  // Noise off everywhere and full-state perception: a deterministic world for tests.
  Params noiseless() const;
};

// Reads keepaway.length, .width, .keepers, .takers, .profile ("v19" | "v15" | "classic"),
// .min_dash_power (the profile's by default), .noise ("on" | "off"),
// .movement_noise, .kick_noise, .turn_noise, .perception ("noisy" | "full"),
// .pass_end_speed, .max_cycles, .intercept_model ("runner" | "framework"),
// .visible_angle (degrees), .visible_distance (m), .view_width ("narrow" | "normal" |
// "wide") and .view_quality ("high" | "low").
Params read_params(ConfigReader& config);

}  // namespace testbed::keepaway
