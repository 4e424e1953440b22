#include "sims/doublepole/dynamics.hpp"

#include <cmath>

#include "core/math.hpp"

namespace testbed::doublepole {

namespace {

struct Pole {
  double effective_mass, effective_force, damping;  // damping: mu_p dtheta / (m l)
};

Pole pole(const Model& m, double mass, double half, double theta, double dtheta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double damping = m.hinge_friction * dtheta / (mass * half);
  return Pole{mass * (1.0 - 0.75 * c * c),
              mass * half * dtheta * dtheta * s + 0.75 * mass * c * (damping - m.g * s), damping};
}

double pole_acceleration(const Model& m, double half, double theta, const Pole& p, double ddx) {
  return -0.75 * (ddx * std::cos(theta) - m.g * std::sin(theta) + p.damping) / half;
}

State add(const State& s, const State& d, double h) {
  return {s.x + h * d.x,           s.dx + h * d.dx,
          s.theta1 + h * d.theta1, s.dtheta1 + h * d.dtheta1,
          s.theta2 + h * d.theta2, s.dtheta2 + h * d.dtheta2};
}

}  // namespace

State derivative(const Model& m, const State& s, double force) {
  const Pole p1 = pole(m, m.pole1_mass, m.pole1_half, s.theta1, s.dtheta1);
  const Pole p2 = pole(m, m.pole2_mass, m.pole2_half, s.theta2, s.dtheta2);
  const double ddx =
      (force - m.cart_friction * sign(s.dx) + p1.effective_force + p2.effective_force) /
      (m.cart_mass + p1.effective_mass + p2.effective_mass);
  return {s.dx,      ddx,
          s.dtheta1, pole_acceleration(m, m.pole1_half, s.theta1, p1, ddx),
          s.dtheta2, pole_acceleration(m, m.pole2_half, s.theta2, p2, ddx)};
}

State rk4_step(const Model& m, const State& s, double force, double h) {
  const State k1 = derivative(m, s, force);
  const State k2 = derivative(m, add(s, k1, h / 2), force);
  const State k3 = derivative(m, add(s, k2, h / 2), force);
  const State k4 = derivative(m, add(s, k3, h), force);
  State out = s;
  out = add(out, k1, h / 6);
  out = add(out, k2, h / 3);
  out = add(out, k3, h / 3);
  out = add(out, k4, h / 6);
  return out;
}

}  // namespace testbed::doublepole
