#pragma once
// 2-D vectors and the soccer server's angle conventions: angles in degrees, normalised to
// (-180, 180], measured counter-clockwise from +x (the server's y axis points down; the
// region is symmetric, so we keep y up throughout and never mix the two).
#include <cmath>

#include "core/math.hpp"

namespace testbed::keepaway {

inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

struct Vec2 {
  double x = 0.0, y = 0.0;

  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  Vec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  bool operator==(const Vec2&) const = default;

  // sqrt rather than std::hypot: glibc's hypot guards against overflow at several times
  // the cost, and nothing here comes near it.
  double norm() const { return std::sqrt(x * x + y * y); }
  // Squared length and distance: comparisons against a fixed radius need no sqrt.
  double norm2() const { return x * x + y * y; }
  double dot(Vec2 o) const { return x * o.x + y * o.y; }
  double cross(Vec2 o) const { return x * o.y - y * o.x; }
  double dist(Vec2 o) const { return (*this - o).norm(); }
  double dist2(Vec2 o) const { return (*this - o).norm2(); }
  // Direction in degrees, (-180, 180]; 0 for the zero vector.
  double dir_deg() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x) * kRadToDeg; }
  static Vec2 polar(double r, double deg) {
    return {r * std::cos(deg * kDegToRad), r * std::sin(deg * kDegToRad)};
  }
  // Same direction, length `r` (the zero vector stays zero).
  Vec2 with_norm(double r) const {
    const double n = norm();
    return n > 0.0 ? *this * (r / n) : Vec2{};
  }
};

// Normalises to (-180, 180]. Angles here are almost always within one turn, so the
// exact remainder is only needed far outside.
inline double norm_deg(double a) {
  if (a > 540.0 || a < -540.0) a = std::remainder(a, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

}  // namespace testbed::keepaway
