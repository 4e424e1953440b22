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

}  // namespace testbed::keepaway
