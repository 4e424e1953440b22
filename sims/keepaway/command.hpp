#pragma once
// One body command per player per cycle, as the soccer server allows.
namespace testbed::keepaway {

struct Command {
  enum class Kind { none, dash, turn, kick };
  Kind kind = Kind::none;
  double power = 0.0;    // dash, kick
  double dir_deg = 0.0;  // kick direction relative to the body
  double moment = 0.0;   // turn, degrees

  static Command dash(double power) { return {Kind::dash, power, 0.0, 0.0}; }
  static Command turn(double moment) { return {Kind::turn, 0.0, 0.0, moment}; }
  static Command kick(double power, double dir_deg) { return {Kind::kick, power, dir_deg, 0.0}; }
};

// The command as the framework's players send it: [UvA] SoccerCommand::makeDashCommand,
// makeKickCommand and makeTurnCommand print every argument as (int), so the server
// executes each power, direction and moment truncated towards zero, while the player's
// own world model predicts the effect of the values it chose.
inline Command as_sent(const Command& c) {
  return {c.kind, static_cast<double>(static_cast<int>(c.power)),
          static_cast<double>(static_cast<int>(c.dir_deg)),
          static_cast<double>(static_cast<int>(c.moment))};
}

}  // namespace testbed::keepaway
