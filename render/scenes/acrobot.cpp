#include "render/scenes/acrobot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace testbed::render {

SceneLayout acrobot_layout(const acrobot::AcrobotTrajectory& t, int width, int height) {
  const double reach = t.l1 + t.l2;
  return fit_scene(width, height, 2.0 * reach, 2.0 * reach, 0.04);
}

AcrobotPose acrobot_pose(const acrobot::AcrobotTrajectory& t, const acrobot::AcrobotFrame& f) {
  const double a1 = f.theta1, a2 = f.theta1 + f.theta2;
  const Point elbow{t.l1 * std::sin(a1), -t.l1 * std::cos(a1)};
  return {elbow, {elbow.x + t.l2 * std::sin(a2), elbow.y - t.l2 * std::cos(a2)}};
}

AcrobotScene::AcrobotScene(acrobot::AcrobotTrajectory trajectory, int episode, int width,
                           int height)
    : t_(std::move(trajectory)), episode_(episode), layout_(acrobot_layout(t_, width, height)) {}

double AcrobotScene::link_width_px() const { return std::max(3.0, 0.07 * layout_.pixels_per_m); }

void AcrobotScene::draw(Painter& painter, std::size_t frame) const {
  const SceneLayout& l = layout_;
  const acrobot::AcrobotFrame& f = t_.frames[frame];
  painter.clear(palette::kBackground);

  // The goal: the tip higher than one link length above the pivot.
  const double reach = t_.l1 + t_.l2;
  const Point g0 = l.to_pixel(-reach, t_.l1), g1 = l.to_pixel(reach, t_.l1);
  painter.line(g0, g1, std::max(2.0, 0.01 * l.pixels_per_m), palette::kGoalLine);

  const AcrobotPose pose = acrobot_pose(t_, f);
  const Point pivot = l.to_pixel(0.0, 0.0);
  const Point elbow = l.to_pixel(pose.elbow.x, pose.elbow.y);
  const Point tip = l.to_pixel(pose.tip.x, pose.tip.y);
  const double w = link_width_px();
  painter.line(pivot, elbow, w, palette::kLink1);
  painter.line(elbow, tip, w, palette::kLink2);

  // The torque at the elbow: an arc whose length is the torque's share of 1 N m (the
  // task's largest), clockwise on screen for a positive (counter-clockwise) torque.
  if (f.torque != 0.0) {
    const double share = std::min(1.0, std::abs(f.torque));
    const double link2_dir = std::atan2(tip.y - elbow.y, tip.x - elbow.x);
    const double sweep = share * 0.75 * std::numbers::pi * (f.torque > 0.0 ? -1.0 : 1.0);
    painter.arc(elbow, 2.8 * w, link2_dir, link2_dir + sweep, std::max(2.0, 0.4 * w),
                f.torque > 0.0 ? palette::kTorquePositive : palette::kTorqueNegative);
  }
  painter.disc(pivot, 0.8 * w, palette::kJoint);
  painter.disc(elbow, 0.7 * w, palette::kJoint);
  painter.disc(tip, 0.5 * w, palette::kJoint);

  char line1[256], line2[256];
  std::snprintf(line1, sizeof line1, "episode %d   t %.2f s   decision %zu   policy %s", episode_,
                f.t, frame, t_.policy.c_str());
  std::snprintf(line2, sizeof line2, "case %d  %s   torque %+.0f N m   tip height %+.2f m",
                t_.case_id, t_.engine.c_str(), f.torque, pose.tip.y);
  std::string second = line2;
  if (frame + 1 == t_.frames.size())
    second += t_.reached ? "   goal reached" : "   goal not reached";
  draw_hud(painter, l, line1, second);
  painter.flush();
}

}  // namespace testbed::render
