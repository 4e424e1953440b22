#include "render/scenes/keepaway.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace testbed::render {

namespace {

// The field is drawn with this much grass beyond the region, so an "out" ball shows.
constexpr double kSurroundM = 1.5;

}  // namespace

SceneLayout keepaway_layout(const keepaway::KeepawayTrajectory& t, int width, int height) {
  return fit_scene(width, height, t.length + 2.0 * kSurroundM, t.width + 2.0 * kSurroundM, 0.02);
}

KeepawayScene::KeepawayScene(keepaway::KeepawayTrajectory trajectory, int episode, int width,
                             int height, std::optional<bool> view_cones)
    : t_(std::move(trajectory)),
      episode_(episode),
      layout_(keepaway_layout(t_, width, height)),
      receivers_(t_.frames.size(), -1),
      // Spec section 4: 4 cycles of taker possession since rcssserver 10.0.4, 5 before.
      turnover_limit_(t_.profile == "classic" ? 5 : 4),
      view_cones_(view_cones.value_or(t_.restricted())) {
  // A pass is in flight from the cycle it is kicked until another keeper controls the
  // ball or a taker touches it.
  int receiver = -1, passer = -1;
  for (std::size_t i = 0; i < t_.frames.size(); ++i) {
    const keepaway::KeepawayFrame& f = t_.frames[i];
    if (f.pass_from >= 0) {
      passer = f.pass_from;
      receiver = f.pass_to;
    } else if (receiver >= 0) {
      const bool taker_touched =
          std::any_of(f.kickers.begin(), f.kickers.end(), [&](int k) { return k >= t_.keepers; });
      if (taker_touched || (f.holder >= 0 && f.holder != passer)) receiver = passer = -1;
    }
    receivers_[i] = receiver;
  }
}

double KeepawayScene::player_radius_px() const {
  return std::max(4.0, t_.player_radius * layout_.pixels_per_m);
}

double KeepawayScene::holder_ring_radius_px() const {
  return player_radius_px() + std::max(2.0, 0.3 * player_radius_px());
}

double KeepawayScene::ball_radius_px() const {
  return std::max(3.0, t_.ball_radius * layout_.pixels_per_m);
}

void KeepawayScene::draw(Painter& painter, std::size_t frame) const {
  const SceneLayout& l = layout_;
  const keepaway::KeepawayFrame& f = t_.frames[frame];
  painter.clear(palette::kBackground);

  const double hl = t_.length / 2.0, hw = t_.width / 2.0;
  const Point a = l.to_pixel(-hl - kSurroundM, hw + kSurroundM);
  const Point b = l.to_pixel(hl + kSurroundM, -hw - kSurroundM);
  painter.fill_pixels(static_cast<int>(std::lround(a.x)), static_cast<int>(std::lround(a.y)),
                      static_cast<int>(std::lround(b.x)), static_cast<int>(std::lround(b.y)),
                      palette::kField);
  // The region's border, at least 2 pixels wide, so some pixel along it is fully covered
  // wherever it falls.
  const double line_w = std::max(2.0, 0.06 * l.pixels_per_m);
  const Point c0 = l.to_pixel(-hl, hw), c1 = l.to_pixel(hl, hw), c2 = l.to_pixel(hl, -hw),
              c3 = l.to_pixel(-hl, -hw);
  painter.line(c0, c1, line_w, palette::kFieldLine);
  painter.line(c1, c2, line_w, palette::kFieldLine);
  painter.line(c2, c3, line_w, palette::kFieldLine);
  painter.line(c3, c0, line_w, palette::kFieldLine);

  if (view_cones_) draw_view_cones(painter, f);
  const double pr = player_radius_px(), br = ball_radius_px();
  const Point ball = l.to_pixel(f.ball_x, f.ball_y);
  const int receiver = receivers_[frame];
  if (receiver >= 0 && receiver < static_cast<int>(f.players.size())) {
    const keepaway::PlayerPose& r = f.players[static_cast<std::size_t>(receiver)];
    painter.line(ball, l.to_pixel(r.x, r.y), std::max(1.5, 0.4 * pr), palette::kPass);
  }
  for (std::size_t i = 0; i < f.players.size(); ++i) {
    const keepaway::PlayerPose& p = f.players[i];
    const Point c = l.to_pixel(p.x, p.y);
    const bool keeper = static_cast<int>(i) < t_.keepers;
    painter.disc(c, pr, keeper ? palette::kKeeper : palette::kTaker);
    // The body direction: a tick on the outer half of the disc (the centre keeps the team
    // colour). World angles are counter-clockwise with y up; the screen's y points down.
    const double ux = std::cos(p.angle), uy = -std::sin(p.angle);
    painter.line({c.x + ux * 0.3 * pr, c.y + uy * 0.3 * pr}, {c.x + ux * pr, c.y + uy * pr},
                 std::max(2.0, 0.3 * pr), palette::kBodyTick);
    if (static_cast<int>(i) == f.holder) {
      painter.ring(c, holder_ring_radius_px(), std::max(2.5, 0.2 * pr), palette::kHolderRing);
    }
  }
  painter.disc(ball, br, palette::kBall);
  draw_status(painter, frame);
  painter.flush();
}

void KeepawayScene::draw_view_cones(Painter& painter, const keepaway::KeepawayFrame& f) const {
  // The cone has no far edge (the server sees to the pitch's diagonal): it is drawn a
  // third of the region's side out, enough to read its direction.
  const double reach = std::min(t_.length, t_.width) / 3.0 * layout_.pixels_per_m;
  const double half = t_.view_cone_deg / 2.0 * M_PI / 180.0;
  for (std::size_t i = 0; i < f.players.size(); ++i) {
    const keepaway::PlayerPose& p = f.players[i];
    const Point c = layout_.to_pixel(p.x, p.y);
    const bool keeper = static_cast<int>(i) < t_.keepers;
    // Screen angles turn clockwise (y down): the world's head angle, negated.
    const double head = -(p.angle + p.neck);
    if (t_.restricted())
      painter.sector(c, reach, head - half, head + half,
                     keeper ? palette::kKeeperCone : palette::kTakerCone);
    if (t_.visible_distance > 0.0)
      painter.ring(c, t_.visible_distance * layout_.pixels_per_m, 1.5, palette::kCloseRange);
  }
}

void KeepawayScene::draw_status(Painter& painter, std::size_t frame) const {
  const keepaway::KeepawayFrame& f = t_.frames[frame];
  char line1[256], line2[256];
  std::snprintf(line1, sizeof line1, "episode %d   t %.1f s   cycle %ld   policy %s", episode_,
                static_cast<double>(f.cycle) / 10.0, f.cycle, t_.policy.c_str());
  std::snprintf(line2, sizeof line2, "%dv%d  %g x %g m  %s   takers' counter %d/%d", t_.keepers,
                t_.takers, t_.length, t_.width, t_.profile.c_str(), f.counter, turnover_limit_);
  std::string second = line2;
  if (t_.restricted()) {
    char view[64];
    std::snprintf(view, sizeof view, "   view %g deg", t_.view_cone_deg);
    second += view;
  }
  if (frame + 1 == t_.frames.size() && !t_.end_cause.empty()) second += "   end: " + t_.end_cause;
  draw_hud(painter, layout_, line1, second);
}

}  // namespace testbed::render
