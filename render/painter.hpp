#pragma once
// 2-D drawing in pixel coordinates (origin at the top left, y down) on the current GL
// context. Edges are anti-aliased by a one-pixel feather whose alpha falls from 1 to 0,
// so the result is the same on any GL implementation that blends and interpolates colours
// (no multisampling needed, which OSMesa lacks). Shapes are collected as triangles and
// drawn in one call by flush(): per-vertex immediate-mode calls cost several times the
// rasterisation of a frame this simple.
#include <cstdint>
#include <string_view>
#include <vector>

#include "render/color.hpp"

namespace testbed::render {

struct Point {
  double x = 0.0, y = 0.0;
};

class Painter {
 public:
  // Sets up the projection, blending and viewport for a width x height frame.
  Painter(int width, int height);

  // Clears the frame (and drops shapes not yet flushed, which it would cover).
  void clear(Color c);
  // An opaque axis-aligned block of whole pixels [x0, x1) x [y0, y1), filled by a scissored
  // clear: a large blended quad costs llvmpipe several times as much.
  void fill_pixels(int x0, int y0, int x1, int y1, Color c);
  // Axis-aligned, from (x0, y0) to (x1, y1), not anti-aliased (scenes align them to pixels).
  void rect(double x0, double y0, double x1, double y1, Color c);
  void disc(Point centre, double radius, Color c);
  // A circle outline `width` pixels wide, centred on `radius`.
  void ring(Point centre, double radius, double width, Color c);
  // A straight stroke with square ends.
  void line(Point a, Point b, double width, Color c);
  // An arc of a circle from angle `from` to `to` (radians, screen orientation: clockwise
  // with y down), `width` pixels wide.
  void arc(Point centre, double radius, double from, double to, double width, Color c);
  // A filled slice of a disc from angle `from` to `to` (as arc()), its round edge feathered.
  void sector(Point centre, double radius, double from, double to, Color c);
  // The text's top-left corner at (x, y); `scale` screen pixels per font pixel.
  void text(double x, double y, std::string_view s, int scale, Color c);
  // Draws the shapes collected so far, in order.
  void flush();

 private:
  struct Vertex {
    float x, y;
    std::uint8_t r, g, b, a;
  };
  void vertex(double x, double y, Color c, double alpha);
  void quad(Point p0, Point p1, Point p2, Point p3, Color c, double a01, double a23);
  void band(Point c, double inner, double outer, double from, double to, int n, Color col,
            double a_in, double a_out);

  int height_;
  std::vector<Vertex> triangles_;
};

}  // namespace testbed::render
