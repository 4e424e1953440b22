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

}  // namespace testbed
