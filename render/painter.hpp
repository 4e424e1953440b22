#pragma once
// 2-D drawing in pixel coordinates (origin at the top left, y down) on the current GL
// context. Edges are anti-aliased by a one-pixel feather whose alpha falls from 1 to 0,
// so the result is the same on any GL implementation that blends and interpolates colours
// (no multisampling needed, which OSMesa lacks).
#include <string_view>

#include "render/color.hpp"

namespace testbed::render {

struct Point {
  double x = 0.0, y = 0.0;
};

class Painter {
 public:
  // Sets up the projection, blending and viewport for a width x height frame.
  Painter(int width, int height);

  void clear(Color c) const;
  // Axis-aligned, from (x0, y0) to (x1, y1), not anti-aliased (scenes align them to pixels).
  void rect(double x0, double y0, double x1, double y1, Color c) const;
  void disc(Point centre, double radius, Color c) const;
  // A circle outline `width` pixels wide, centred on `radius`.
  void ring(Point centre, double radius, double width, Color c) const;
  // A straight stroke with square ends.
  void line(Point a, Point b, double width, Color c) const;
  // An arc of a circle from angle `from` to `to` (radians, screen orientation: clockwise
  // with y down), `width` pixels wide.
  void arc(Point centre, double radius, double from, double to, double width, Color c) const;
  // The text's top-left corner at (x, y); `scale` screen pixels per font pixel.
  void text(double x, double y, std::string_view s, int scale, Color c) const;
};

}  // namespace testbed::render
