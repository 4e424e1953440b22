#pragma once
// A recorded acrobot episode: one frame per decision instant (the start and after every
// decision), enough to draw it again without a physics engine. The file is JSON with a
// format name and version; loading validates every field.
#include <string>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"

namespace testbed::acrobot {

struct AcrobotFrame {
  double t = 0.0;  // simulated seconds since the start
  double theta1 = 0.0, theta2 = 0.0, dtheta1 = 0.0, dtheta2 = 0.0;
  double torque = 0.0;  // N m applied from this frame to the next (0 on the last frame)
};

struct AcrobotTrajectory {
  // What a renderer needs of the task: geometry, timing, labels.
  int case_id = 1;
  std::string engine;
  std::string policy;
  double l1 = 1.0, l2 = 1.0, lc = 0.5;
  double decision_interval_s = 0.2;
  bool reached = false;
  int decisions = 0;
  std::vector<AcrobotFrame> frames;
};

Json to_json(const AcrobotTrajectory& t);
// Throws FileError naming `source` and the offending key or frame.
AcrobotTrajectory acrobot_trajectory_from_json(const Json& doc, std::string_view source);

}  // namespace testbed::acrobot
