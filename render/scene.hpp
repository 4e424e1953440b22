#pragma once
// A recorded episode as something to draw: how many recorded frames it has, at what rate
// they were recorded, and how to draw any one of them into a frame of the scene's size.
#include <cstddef>
#include <string_view>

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

// Where the world lies in a frame: two HUD lines at the top, below them the world (metres,
// x right, y up) fitted, centred, with a margin.
struct SceneLayout {
  int width = 0, height = 0;
  int text_scale = 1;  // screen pixels per font pixel: 1 per 360 rows, at least 1
  int hud_height = 0;
  double pixels_per_m = 1.0;
  double origin_x = 0.0, origin_y = 0.0;  // pixel of the world origin
  Point to_pixel(double x, double y) const {
    return {origin_x + x * pixels_per_m, origin_y - y * pixels_per_m};
  }
};

// Fits a world_w x world_h metre rectangle, centred on the world origin, below the HUD,
// leaving margin_fraction of the frame's smaller side free round it.
SceneLayout fit_scene(int width, int height, double world_w, double world_h,
                      double margin_fraction);

// The HUD: `first` bright, `second` dimmer below it, at the top left.
void draw_hud(Painter& painter, const SceneLayout& layout, std::string_view first,
              std::string_view second);

}  // namespace testbed::render
