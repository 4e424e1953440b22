#pragma once
// The double-pole state: cart position and velocity, then each pole's angle from the
// upward vertical (positive leans towards +x) and its rate.
#include <array>

namespace testbed::doublepole {

struct State {
  double x = 0.0, dx = 0.0;            // m, m/s
  double theta1 = 0.0, dtheta1 = 0.0;  // rad, rad/s: the long pole
  double theta2 = 0.0, dtheta2 = 0.0;  // rad, rad/s: the short pole

  std::array<double, 6> as_array() const { return {x, dx, theta1, dtheta1, theta2, dtheta2}; }
  static State from_array(const std::array<double, 6>& a) {
    return {a[0], a[1], a[2], a[3], a[4], a[5]};
  }
};

}  // namespace testbed::doublepole
