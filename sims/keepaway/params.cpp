#include "sims/keepaway/params.hpp"

#include "core/config.hpp"
#include "core/error.hpp"

namespace testbed::keepaway {

Params Params::noiseless() const {
  Params p = *this;
  p.noise = NoiseParams::off();
  return p;
}

namespace {
void read_vision(ConfigReader& config, Params& p) {
  VisionParams& v = p.vision;
  v.visible_angle = config.real("keepaway.visible_angle", v.visible_angle, 1.0, 360.0);
  v.visible_distance = config.real("keepaway.visible_distance", v.visible_distance, 0.0, 100.0);
  v.width = *kViewWidths.find(
      config.choice("keepaway.view_width", kViewWidths.name(v.width), kViewWidths.names()));
  v.quality = *kViewQualities.find(config.choice(
      "keepaway.view_quality", kViewQualities.name(v.quality), kViewQualities.names()));
  const char* keys[] = {"keepaway.visible_angle", "keepaway.visible_distance",
                        "keepaway.view_width", "keepaway.view_quality"};
  if (p.noise.perception == Perception::full) {
    for (const char* key : keys) {
      if (config.given(key)) {
        throw ConfigError(std::string("'") + key +
                          "' needs noisy perception (keepaway.noise = \"on\" and keepaway.perception "
                          "= \"noisy\"): full perception sees the whole field every cycle");
      }
    }
  }
}
}  // namespace

// The defaults are Params' own (one source).
Params read_params(ConfigReader& config) {
  Params p;
  p.length = config.real("keepaway.length", p.length, 5.0, 100.0);
  p.width = config.real("keepaway.width", p.width, 5.0, 100.0);
  p.keepers = static_cast<int>(config.integer("keepaway.keepers", p.keepers, 2, kMaxKeepers));
  p.takers = static_cast<int>(config.integer("keepaway.takers", p.takers, 1, kMaxTakers));
  p.profile = *profile_from_name(
      config.choice("keepaway.profile", profile_name(p.profile), {"v19", "v15", "classic"}));
  p.server = ServerParams::for_profile(p.profile);
  p.server.min_dash_power =
      config.real("keepaway.min_dash_power", p.server.min_dash_power, -100.0, 0.0);
  const bool noise_on = config.choice("keepaway.noise", "on", {"on", "off"}) == "on";
  const char* scales[] = {"keepaway.movement_noise", "keepaway.kick_noise", "keepaway.turn_noise",
                          "keepaway.perception"};
  if (!noise_on) {
    for (const char* key : scales) {
      if (config.given(key)) {
        throw ConfigError(std::string("keepaway.noise = \"off\" turns every noise source off; "
                                      "remove '") +
                          key + "' or set keepaway.noise = \"on\"");
      }
    }
    p.noise = NoiseParams::off();
  } else {
    p.noise.movement = config.real(scales[0], p.noise.movement, 0.0, 10.0);
    p.noise.kick = config.real(scales[1], p.noise.kick, 0.0, 10.0);
    p.noise.turn = config.real(scales[2], p.noise.turn, 0.0, 10.0);
    const char* perception = p.noise.perception == Perception::full ? "full" : "noisy";
    p.noise.perception = config.choice(scales[3], perception, {"noisy", "full"}) == "full"
                             ? Perception::full
                             : Perception::noisy;
  }
  p.pass_end_speed = config.real("keepaway.pass_end_speed", p.pass_end_speed, 0.1, 3.0);
  p.max_cycles = config.integer("keepaway.max_cycles", p.max_cycles, 0, 1000000000);
  p.intercept_model =
      config.choice("keepaway.intercept_model", "runner", {"runner", "framework"}) == "framework"
          ? InterceptModel::framework
          : InterceptModel::runner;
  read_vision(config, p);
  return p;
}

}  // namespace testbed::keepaway
