#pragma once
// The double pole from the side: the track with its limits, the cart, both poles, the
// push as an arrow from the cart, and a HUD (episode, time, decision, policy, variant,
// engine, push, angles, the result on the last frame).
#include "render/scene.hpp"
#include "trajectory/doublepole.hpp"

namespace testbed::render {

// The track and the long pole's full reach fitted into a width x height frame, the track
// centre at the world origin.
SceneLayout doublepole_layout(const doublepole::DoublePoleTrajectory& t, int width, int height);

class DoublePoleScene final : public Scene {
 public:
  DoublePoleScene(doublepole::DoublePoleTrajectory trajectory, int episode, int width, int height);
  std::size_t frames() const override { return t_.frames.size(); }
  double frame_rate() const override { return 1.0 / t_.decision_interval_s; }
  void draw(Painter& painter, std::size_t frame) const override;
  const SceneLayout& layout() const { return layout_; }

 private:
  doublepole::DoublePoleTrajectory t_;
  int episode_;
  SceneLayout layout_;
};

}  // namespace testbed::render
