#pragma once
// A recorded double-pole episode, enough to draw it again without a physics engine: one
// frame per decision instant (the start and after every decision). Plain data for the
// renderer (render/scenes/doublepole.hpp); the episode fills it (DoublePoleEpisode::record_to).
// The file is JSON with a format name and version; loading validates every field.
#include <string>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"

namespace testbed::doublepole {

struct DoublePoleFrame {
  double t = 0.0;  // simulated seconds since the start
  double x = 0.0, theta1 = 0.0, theta2 = 0.0;
  double force = 0.0;  // N applied from this frame to the next (0 on the last frame)
};

struct DoublePoleTrajectory {
  std::string engine, policy;
  bool velocities = true;
  double pole1_half = 0.5, pole2_half = 0.05;  // m
  double track_limit_m = 2.4, failure_angle = 0.628329, force_n = 10.0;
  double decision_interval_s = 0.02;
  bool balanced = false;  // lasted every decision it was given
  int decisions = 0;
  std::vector<DoublePoleFrame> frames;
};

Json to_json(const DoublePoleTrajectory& t);
// Throws FileError naming `source` and the offending key or frame.
DoublePoleTrajectory doublepole_trajectory_from_json(const Json& doc, std::string_view source);

}  // namespace testbed::doublepole
