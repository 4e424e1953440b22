#pragma once
// The acrobot from the front: both links and joints, the goal height line (tip one link
// length above the pivot), the applied torque as an arc at the elbow, and a HUD (episode,
// time, decision, policy, case, torque, tip height, the result on the last frame).
#include "render/scene.hpp"
#include "trajectory/acrobot.hpp"

namespace testbed::render {

// Both links' full reach round the pivot fitted into a width x height frame, the pivot at
// the world origin.
SceneLayout acrobot_layout(const acrobot::AcrobotTrajectory& t, int width, int height);

// Joint positions in metres, pivot at the origin, y up. Angles as Sutton & Barto: theta1
// = 0 hanging straight down, counter-clockwise positive, theta2 relative to link 1.
struct AcrobotPose {
  Point elbow, tip;
};
AcrobotPose acrobot_pose(const acrobot::AcrobotTrajectory& t, const acrobot::AcrobotFrame& f);

class AcrobotScene final : public Scene {
 public:
  AcrobotScene(acrobot::AcrobotTrajectory trajectory, int episode, int width, int height);
  std::size_t frames() const override { return t_.frames.size(); }
  double frame_rate() const override { return 1.0 / t_.decision_interval_s; }
  void draw(Painter& painter, std::size_t frame) const override;
  const SceneLayout& layout() const { return layout_; }
  double link_width_px() const;

 private:
  acrobot::AcrobotTrajectory t_;
  int episode_;
  SceneLayout layout_;
};

}  // namespace testbed::render
