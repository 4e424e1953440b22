#pragma once
// One body command per player per cycle, as the soccer server allows, and with it at most
// one turn_neck.
#include <cmath>

namespace testbed::keepaway {

struct Command {
  enum class Kind { none, dash, turn, kick };
  Kind kind = Kind::none;
  double power = 0.0;    // dash, kick
  double dir_deg = 0.0;  // kick direction relative to the body
  double moment = 0.0;   // turn, degrees
  bool turns_neck = false;
  double neck_moment = 0.0;  // turn_neck, degrees (added to the neck's angle to the body)

  static Command dash(double power) { return {Kind::dash, power, 0.0, 0.0}; }
  static Command turn(double moment) { return {Kind::turn, 0.0, 0.0, moment}; }
  static Command kick(double power, double dir_deg) { return {Kind::kick, power, dir_deg, 0.0}; }
  Command with_neck(double moment_deg) const {
    Command c = *this;
    c.turns_neck = true;
    c.neck_moment = moment_deg;
    return c;
  }
};

// The command as the framework's players send it: [UvA] SoccerCommand::makeDashCommand,
// makeKickCommand and makeTurnCommand print every argument as (int), so the server
// executes each power, direction and moment truncated towards zero, while the player's
// own world model predicts the effect of the values it chose. A turn_neck goes the same
// way, and one whose truncated moment is outside [-180, 180] is sent as (turn_neck 0)
// ([UvA] makeTurnNeckCommand).
inline Command as_sent(const Command& c) {
  const auto truncated = [](double v) { return static_cast<double>(static_cast<int>(v)); };
  const double neck = truncated(c.neck_moment);
  return {c.kind,          truncated(c.power), truncated(c.dir_deg), truncated(c.moment),
          c.turns_neck, std::abs(neck) <= 180.0 ? neck : 0.0};
}

}  // namespace testbed::keepaway
