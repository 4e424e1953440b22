#pragma once
// Acrobot state in Sutton & Barto's convention: theta1 from the downward vertical,
// counter-clockwise positive; theta2 of link 2 relative to link 1 (0 = straight).
#include <array>

#include "core/math.hpp"

namespace testbed::acrobot {

struct State {
  double theta1 = 0.0;   // rad
  double theta2 = 0.0;   // rad
  double dtheta1 = 0.0;  // rad/s
  double dtheta2 = 0.0;  // rad/s

  std::array<double, 4> as_array() const { return {theta1, theta2, dtheta1, dtheta2}; }
  static State from_array(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }
  // Angles wrapped to (-pi, pi]; rates unchanged.
  State wrapped() const { return {wrap_angle(theta1), wrap_angle(theta2), dtheta1, dtheta2}; }
};

// Seed 001 measures theta1 counter-clockwise from the positive horizontal axis, so its
// hanging state is 1.5 pi (spec section 3).
inline double theta1_from_seed(double theta1_seed) { return wrap_angle(theta1_seed - 1.5 * kPi); }

}  // namespace testbed::acrobot
