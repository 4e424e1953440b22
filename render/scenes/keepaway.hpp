#pragma once
// Keepaway from above: the region and its border, keepers and takers as discs in their
// team colours with a tick for the body direction, the ball, a ring round the holder,
// the line of a pass in flight, and a HUD (episode, time, cycle, policy, the takers'
// possession counter, the end cause on the last frame). With restricted vision each
// player's view cone (round its head: body + neck) and close range are drawn beneath.
#include <optional>
#include <string>
#include <vector>

#include "render/scene.hpp"
#include "trajectory/keepaway.hpp"

namespace testbed::render {

// The region with its grass surround fitted into a width x height frame, the region's
// centre at the world origin.
SceneLayout keepaway_layout(const keepaway::KeepawayTrajectory& t, int width, int height);

class KeepawayScene final : public Scene {
 public:
  // `episode` is the number shown in the HUD (1-based); `view_cones`: draw the players'
  // view cones (default: when the trajectory's vision is restricted).
  KeepawayScene(keepaway::KeepawayTrajectory trajectory, int episode, int width, int height,
                std::optional<bool> view_cones = std::nullopt);
  std::size_t frames() const override { return t_.frames.size(); }
  double frame_rate() const override { return 10.0; }  // one frame per 100 ms cycle
  void draw(Painter& painter, std::size_t frame) const override;

  const SceneLayout& layout() const { return layout_; }
  // The keeper a pass in flight at `frame` goes to, or -1.
  int pass_receiver(std::size_t frame) const { return receivers_[frame]; }
  // Pixel radii (never under a few pixels, so small frames still show everything).
  double player_radius_px() const;
  double ball_radius_px() const;
  double holder_ring_radius_px() const;

 private:
  void draw_status(Painter& painter, std::size_t frame) const;  // the HUD's two lines
  void draw_view_cones(Painter& painter, const keepaway::KeepawayFrame& f) const;

  keepaway::KeepawayTrajectory t_;
  int episode_;
  SceneLayout layout_;
  std::vector<int> receivers_;
  int turnover_limit_;
  bool view_cones_;
};

}  // namespace testbed::render
