#pragma once
// The acrobot from the front: both links and joints, the goal height line (tip one link
// length above the pivot), the applied torque as an arc at the elbow, and a HUD (episode,
// time, decision, policy, case, torque, tip height, the result on the last frame).
#include "render/scene.hpp"
#include "sims/acrobot/trajectory.hpp"

namespace testbed::render {

struct AcrobotLayout {
  double pixels_per_m = 1.0;
  double origin_x = 0.0, origin_y = 0.0;  // pixel of the pivot
  int hud_height = 0, text_scale = 1;
  Point to_pixel(double x, double y) const {
    return {origin_x + x * pixels_per_m, origin_y - y * pixels_per_m};
  }
};

AcrobotLayout acrobot_layout(const acrobot::Trajectory& t, int width, int height);

// Joint positions in metres, pivot at the origin, y up. Angles as Sutton & Barto: theta1
// = 0 hanging straight down, counter-clockwise positive, theta2 relative to link 1.
struct AcrobotPose {
  Point elbow, tip;
};
AcrobotPose acrobot_pose(const acrobot::Trajectory& t, const acrobot::TrajectoryFrame& f);

class AcrobotScene final : public Scene {
 public:
  AcrobotScene(acrobot::Trajectory trajectory, int episode, int width, int height);
  std::size_t frames() const override { return t_.frames.size(); }
  double frame_rate() const override { return 1.0 / t_.decision_interval_s; }
  void draw(Painter& painter, std::size_t frame) const override;
  const AcrobotLayout& layout() const { return layout_; }
  double link_width_px() const;

 private:
  acrobot::Trajectory t_;
  int episode_;
  int width_, height_;
  AcrobotLayout layout_;
};

}  // namespace testbed::render
