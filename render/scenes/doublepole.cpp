#include "render/scenes/doublepole.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace testbed::render {

namespace {
constexpr double kCartWidth = 0.5, kCartHeight = 0.25;  // m, drawn only (the model has none)
}

SceneLayout doublepole_layout(const doublepole::DoublePoleTrajectory& t, int width, int height) {
  const double span = 2.0 * (t.track_limit_m + kCartWidth);
  const double tall = 2.0 * t.pole1_half + kCartHeight + 0.4;  // 0.2 m free above and below
  SceneLayout l = fit_scene(width, height, span, tall, 0.04);
  l.origin_y += (tall / 2 - 0.2) * l.pixels_per_m;  // the track near the bottom, not centred
  return l;
}

DoublePoleScene::DoublePoleScene(doublepole::DoublePoleTrajectory trajectory, int episode,
                                 int width, int height)
    : t_(std::move(trajectory)), episode_(episode), layout_(doublepole_layout(t_, width, height)) {}

void DoublePoleScene::draw(Painter& painter, std::size_t frame) const {
  const SceneLayout& l = layout_;
  const doublepole::DoublePoleFrame& f = t_.frames[frame];
  painter.clear(palette::kBackground);
  const double px = l.pixels_per_m;
  const double stroke = std::max(2.0, 0.015 * px);

  // The track and its limits, the cart resting on it (the hinges at the cart's top).
  const double reach = t_.track_limit_m + kCartWidth;
  painter.line(l.to_pixel(-reach, 0.0), l.to_pixel(reach, 0.0), stroke, palette::kFieldLine);
  for (double end : {-t_.track_limit_m, t_.track_limit_m})
    painter.line(l.to_pixel(end, -0.1), l.to_pixel(end, 0.15), stroke, palette::kTaker);
  const Point c0 = l.to_pixel(f.x - kCartWidth / 2, kCartHeight);
  const Point c1 = l.to_pixel(f.x + kCartWidth / 2, 0.0);
  painter.rect(c0.x, c0.y, c1.x, c1.y, palette::kKeeper);

  // The push: an arrow from the cart's side, its length the push's share of the largest.
  if (f.force != 0.0) {
    const double share = std::min(1.0, std::abs(f.force) / t_.force_n);
    const double dir = f.force > 0.0 ? 1.0 : -1.0;
    const double from = f.x + dir * kCartWidth / 2, to = from + dir * 0.6 * share;
    const Color colour = f.force > 0.0 ? palette::kTorquePositive : palette::kTorqueNegative;
    painter.line(l.to_pixel(from, kCartHeight / 2), l.to_pixel(to, kCartHeight / 2), stroke,
                 colour);
    painter.line(l.to_pixel(to, kCartHeight / 2),
                 l.to_pixel(to - dir * 0.08, kCartHeight / 2 + 0.06), stroke, colour);
    painter.line(l.to_pixel(to, kCartHeight / 2),
                 l.to_pixel(to - dir * 0.08, kCartHeight / 2 - 0.06), stroke, colour);
  }

  // The poles from the hinge: the long one, then the short one over it.
  const Point hinge = l.to_pixel(f.x, kCartHeight);
  const double w = std::max(3.0, 0.03 * px);
  const auto tip = [&](double half, double theta) {
    return l.to_pixel(f.x + 2.0 * half * std::sin(theta),
                      kCartHeight + 2.0 * half * std::cos(theta));
  };
  painter.line(hinge, tip(t_.pole1_half, f.theta1), w, palette::kLink1);
  painter.line(hinge, tip(t_.pole2_half, f.theta2), w, palette::kLink2);
  painter.disc(hinge, 0.7 * w, palette::kJoint);

  char line1[256], line2[256];
  std::snprintf(line1, sizeof line1, "episode %d   t %.2f s   decision %zu   policy %s", episode_,
                f.t, frame, t_.policy.c_str());
  std::snprintf(line2, sizeof line2,
                "%s velocities  %s   push %+.1f N   x %+.2f m   poles %+.1f, %+.1f deg",
                t_.velocities ? "with" : "without", t_.engine.c_str(), f.force, f.x,
                f.theta1 * 180.0 / std::numbers::pi, f.theta2 * 180.0 / std::numbers::pi);
  std::string second = line2;
  if (frame + 1 == t_.frames.size()) second += t_.balanced ? "   balanced" : "   fell";
  draw_hud(painter, l, line1, second);
  painter.flush();
}

}  // namespace testbed::render
