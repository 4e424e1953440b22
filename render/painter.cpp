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

void color(Color c, double alpha_scale = 1.0) {
  glColor4ub(c.r, c.g, c.b, static_cast<GLubyte>(std::lround(c.a * alpha_scale)));
}

// Enough segments that no chord strays more than a tenth of a pixel from the circle.
int segments_for(double radius) {
  const double chord = 2.0 * std::sqrt(std::max(0.2, 0.2 * radius));
  return std::clamp(static_cast<int>(std::ceil(2.0 * std::numbers::pi * radius / chord)), 12, 256);
}

// A band between radii inner and outer over [from, to], with alpha `a_in` inside and
// `a_out` outside.
void band(Point c, double inner, double outer, double from, double to, int n, Color col,
          double a_in, double a_out) {
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= n; ++i) {
    const double t = from + (to - from) * i / n;
    const double cs = std::cos(t), sn = std::sin(t);
    color(col, a_in);
    glVertex2d(c.x + inner * cs, c.y + inner * sn);
    color(col, a_out);
    glVertex2d(c.x + outer * cs, c.y + outer * sn);
  }
  glEnd();
}

}  // namespace

Painter::Painter(int width, int height) {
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
}

void Painter::clear(Color c) const {
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Painter::rect(double x0, double y0, double x1, double y1, Color c) const {
  color(c);
  glBegin(GL_QUADS);
  glVertex2d(x0, y0);
  glVertex2d(x1, y0);
  glVertex2d(x1, y1);
  glVertex2d(x0, y1);
  glEnd();
}

void Painter::disc(Point centre, double radius, Color c) const {
  const int n = segments_for(radius);
  const double solid = std::max(0.0, radius - kFeather);
  constexpr double kTurn = 2.0 * std::numbers::pi;
  color(c);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(centre.x, centre.y);
  for (int i = 0; i <= n; ++i) {
    const double t = kTurn * i / n;
    glVertex2d(centre.x + solid * std::cos(t), centre.y + solid * std::sin(t));
  }
  glEnd();
  band(centre, solid, radius + kFeather, 0.0, kTurn, n, c, 1.0, 0.0);
}

void Painter::ring(Point centre, double radius, double width, Color c) const {
  arc(centre, radius, 0.0, 2.0 * std::numbers::pi, width, c);
}

void Painter::arc(Point centre, double radius, double from, double to, double width, Color c) const {
  const double half = std::max(kFeather, width / 2.0);
  const double inner = std::max(0.0, radius - half), outer = radius + half;
  const int n = std::max(2, static_cast<int>(segments_for(outer) * std::abs(to - from) /
                                             (2.0 * std::numbers::pi)));
  band(centre, std::max(0.0, inner - kFeather), inner + kFeather, from, to, n, c, 0.0, 1.0);
  band(centre, inner + kFeather, std::max(inner + kFeather, outer - kFeather), from, to, n, c, 1.0, 1.0);
  band(centre, std::max(inner + kFeather, outer - kFeather), outer + kFeather, from, to, n, c, 1.0, 0.0);
}

void Painter::line(Point a, Point b, double width, Color c) const {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (len <= 0.0) return;
  // Unit normal; the stroke is a solid core with a feather strip along each side.
  const double nx = -dy / len, ny = dx / len;
  const double half = width / 2.0;
  const double core = std::max(0.0, half - kFeather), edge = half + kFeather;
  auto strip = [&](double o0, double o1, double a0, double a1) {
    glBegin(GL_QUADS);
    color(c, a0);
    glVertex2d(a.x + nx * o0, a.y + ny * o0);
    glVertex2d(b.x + nx * o0, b.y + ny * o0);
    color(c, a1);
    glVertex2d(b.x + nx * o1, b.y + ny * o1);
    glVertex2d(a.x + nx * o1, a.y + ny * o1);
    glEnd();
  };
  strip(-core, core, 1.0, 1.0);
  strip(core, edge, 1.0, 0.0);
  strip(-core, -edge, 1.0, 0.0);
}

void Painter::text(double x, double y, std::string_view s, int scale, Color c) const {
  color(c);
  glBegin(GL_QUADS);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Glyph& g = glyph(s[i]);
    const double left = x + static_cast<double>(i) * kCellWidth * scale;
    for (int row = 0; row < kGlyphHeight; ++row) {
      for (int col = 0; col < kGlyphWidth; ++col) {
        if (((g[static_cast<std::size_t>(row)] >> (kGlyphWidth - 1 - col)) & 1u) == 0) continue;
        const double px = left + col * scale, py = y + row * scale;
        glVertex2d(px, py);
        glVertex2d(px + scale, py);
        glVertex2d(px + scale, py + scale);
        glVertex2d(px, py + scale);
      }
    }
  }
  glEnd();
}

}  // namespace testbed::render
