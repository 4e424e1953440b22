#include "render/scene.hpp"

#include <algorithm>

namespace testbed::render {

SceneLayout fit_scene(int width, int height, double world_w, double world_h,
                      double margin_fraction) {
  SceneLayout l;
  l.width = width;
  l.height = height;
  l.text_scale = height >= 720 ? height / 360 : 1;
  l.hud_height = 2 * kCellHeight * l.text_scale + 4 * l.text_scale;
  const double margin = margin_fraction * std::min(width, height);
  const double avail_w = width - 2.0 * margin;
  const double avail_h = height - l.hud_height - 2.0 * margin;
  l.pixels_per_m = std::min(avail_w / world_w, avail_h / world_h);
  l.origin_x = width / 2.0;
  l.origin_y = l.hud_height + margin + avail_h / 2.0;
  return l;
}

void draw_hud(Painter& painter, const SceneLayout& l, std::string_view first,
              std::string_view second) {
  const int s = l.text_scale;
  const double x = 0.02 * std::min(l.width, l.height);
  painter.text(x, 2 * s, first, s, palette::kText);
  painter.text(x, 2 * s + kCellHeight * s, second, s, palette::kTextDim);
}

}  // namespace testbed::render
