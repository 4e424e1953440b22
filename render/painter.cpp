#include "render/painter.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/bitmap_font.hpp"

namespace testbed::render {

namespace {

// Half the width of the anti-aliasing feather, in pixels.
constexpr double kFeather = 0.5;
constexpr double kTurn = 2.0 * std::numbers::pi;

// Enough segments that no chord strays more than a tenth of a pixel from the circle.
int segments_for(double radius) {
  const double chord = 2.0 * std::sqrt(std::max(0.2, 0.2 * radius));
  return std::clamp(static_cast<int>(std::ceil(kTurn * radius / chord)), 12, 256);
}

}  // namespace

Painter::Painter(int width, int height) : height_(height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width, height, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  // Colours blend by coverage; the frame's own alpha stays opaque (as clear() left it), so
  // PNG frames are never partly transparent.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glShadeModel(GL_SMOOTH);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
}

void Painter::vertex(double x, double y, Color c, double alpha) {
  triangles_.push_back({static_cast<float>(x), static_cast<float>(y), c.r, c.g, c.b,
                        static_cast<std::uint8_t>(std::lround(c.a * alpha))});
}

// p0 p1 carry alpha a01, p2 p3 alpha a23; corners in order round the quad.
void Painter::quad(Point p0, Point p1, Point p2, Point p3, Color c, double a01, double a23) {
  vertex(p0.x, p0.y, c, a01);
  vertex(p1.x, p1.y, c, a01);
  vertex(p2.x, p2.y, c, a23);
  vertex(p0.x, p0.y, c, a01);
  vertex(p2.x, p2.y, c, a23);
  vertex(p3.x, p3.y, c, a23);
}

void Painter::band(Point c, double inner, double outer, double from, double to, int n, Color col,
                   double a_in, double a_out) {
  double cs0 = std::cos(from), sn0 = std::sin(from);
  for (int i = 1; i <= n; ++i) {
    const double t = from + (to - from) * i / n;
    const double cs1 = std::cos(t), sn1 = std::sin(t);
    quad({c.x + inner * cs0, c.y + inner * sn0}, {c.x + inner * cs1, c.y + inner * sn1},
         {c.x + outer * cs1, c.y + outer * sn1}, {c.x + outer * cs0, c.y + outer * sn0}, col, a_in,
         a_out);
    cs0 = cs1;
    sn0 = sn1;
  }
}

void Painter::clear(Color c) {
  triangles_.clear();
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Painter::fill_pixels(int x0, int y0, int x1, int y1, Color c) {
  flush();  // what was drawn before stays below
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, height_ - y1, x1 - x0, y1 - y0);  // GL counts rows from the bottom
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void Painter::rect(double x0, double y0, double x1, double y1, Color c) {
  quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, c, 1.0, 1.0);
}

void Painter::disc(Point centre, double radius, Color c) {
  const int n = segments_for(radius);
  const double solid = std::max(0.0, radius - kFeather);
  for (int i = 0; i < n; ++i) {
    const double t0 = kTurn * i / n, t1 = kTurn * (i + 1) / n;
    vertex(centre.x, centre.y, c, 1.0);
    vertex(centre.x + solid * std::cos(t0), centre.y + solid * std::sin(t0), c, 1.0);
    vertex(centre.x + solid * std::cos(t1), centre.y + solid * std::sin(t1), c, 1.0);
  }
  band(centre, solid, radius + kFeather, 0.0, kTurn, n, c, 1.0, 0.0);
}

void Painter::sector(Point centre, double radius, double from, double to, Color c) {
  const int n = std::max(2, static_cast<int>(segments_for(radius) * std::abs(to - from) / kTurn));
  const double solid = std::max(0.0, radius - kFeather);
  for (int i = 0; i < n; ++i) {
    const double t0 = from + (to - from) * i / n, t1 = from + (to - from) * (i + 1) / n;
    vertex(centre.x, centre.y, c, 1.0);
    vertex(centre.x + solid * std::cos(t0), centre.y + solid * std::sin(t0), c, 1.0);
    vertex(centre.x + solid * std::cos(t1), centre.y + solid * std::sin(t1), c, 1.0);
  }
  band(centre, solid, radius + kFeather, from, to, n, c, 1.0, 0.0);
}

void Painter::ring(Point centre, double radius, double width, Color c) {
  arc(centre, radius, 0.0, kTurn, width, c);
}

void Painter::arc(Point centre, double radius, double from, double to, double width, Color c) {
  const double half = std::max(kFeather, width / 2.0);
  const double inner = std::max(0.0, radius - half), outer = radius + half;
  const int n = std::max(2, static_cast<int>(segments_for(outer) * std::abs(to - from) / kTurn));
  const double core_in = inner + kFeather, core_out = std::max(core_in, outer - kFeather);
  band(centre, std::max(0.0, inner - kFeather), core_in, from, to, n, c, 0.0, 1.0);
  band(centre, core_in, core_out, from, to, n, c, 1.0, 1.0);
  band(centre, core_out, outer + kFeather, from, to, n, c, 1.0, 0.0);
}

void Painter::line(Point a, Point b, double width, Color c) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (len <= 0.0) return;
  // Unit normal; the stroke is a solid core with a feather strip along each side.
  const double nx = -dy / len, ny = dx / len;
  const double half = width / 2.0;
  const double core = std::max(0.0, half - kFeather), edge = half + kFeather;
  auto strip = [&](double o0, double o1, double a0, double a1) {
    quad({a.x + nx * o0, a.y + ny * o0}, {b.x + nx * o0, b.y + ny * o0},
         {b.x + nx * o1, b.y + ny * o1}, {a.x + nx * o1, a.y + ny * o1}, c, a0, a1);
  };
  strip(-core, core, 1.0, 1.0);
  strip(core, edge, 1.0, 0.0);
  strip(-core, -edge, 1.0, 0.0);
}

void Painter::text(double x, double y, std::string_view s, int scale, Color c) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Glyph& g = glyph(s[i]);
    const double left = x + static_cast<double>(i) * kCellWidth * scale;
    for (int row = 0; row < kGlyphHeight; ++row) {
      // One quad per run of set pixels in the row.
      const unsigned bits = g[static_cast<std::size_t>(row)];
      for (int col = 0; col < kGlyphWidth;) {
        if (((bits >> (kGlyphWidth - 1 - col)) & 1u) == 0) {
          ++col;
          continue;
        }
        int end = col;
        while (end < kGlyphWidth && ((bits >> (kGlyphWidth - 1 - end)) & 1u) != 0) ++end;
        const double x0 = left + col * scale, x1 = left + end * scale;
        const double y0 = y + row * scale, y1 = y0 + scale;
        rect(x0, y0, x1, y1, c);
        col = end;
      }
    }
  }
}

void Painter::flush() {
  if (triangles_.empty()) return;
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &triangles_[0].x);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &triangles_[0].r);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles_.size()));
  triangles_.clear();
}

}  // namespace testbed::render
