#pragma once
#include <cmath>
#include <numbers>

namespace testbed {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Wraps an angle to (-pi, pi]. std::remainder is exact, so this adds no rounding
// beyond the representation of 2*pi itself.
inline double wrap_angle(double a) {
  double r = std::remainder(a, kTwoPi);
  if (r <= -kPi) r += kTwoPi;
  return r;
}

// -1, 0 or +1: the sign of v (0 at 0, as sgn in friction laws).
inline double sign(double v) { return v > 0.0 ? 1.0 : v < 0.0 ? -1.0 : 0.0; }

}  // namespace testbed
