#pragma once
// A recorded episode as something to draw: how many recorded frames it has, at what rate
// they were recorded, and how to draw any one of them into a frame of the scene's size.
#include <cstddef>

#include "render/bitmap_font.hpp"
#include "render/painter.hpp"

namespace testbed::render {

class Scene {
 public:
  virtual ~Scene() = default;
  virtual std::size_t frames() const = 0;
  // Recorded frames per simulated second (keepaway 10, the acrobot 1 / decision interval).
  virtual double frame_rate() const = 0;
  // Draws the whole frame and flushes the painter.
  virtual void draw(Painter& painter, std::size_t frame) const = 0;
};

// The HUD's text size for a frame `height` pixels high: 1 font pixel per 360 rows.
inline int hud_scale(int height) { return height >= 720 ? height / 360 : 1; }

}  // namespace testbed::render
