#include "sims/acrobot/dynamics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace testbed::acrobot {

namespace {

Eigen::Matrix2d mass_matrix_at(const Model& m, double cos_theta2) {
  const double d1 = m.m1 * m.lc1 * m.lc1 +
                    m.m2 * (m.l1 * m.l1 + m.lc2 * m.lc2 + 2.0 * m.l1 * m.lc2 * cos_theta2) + m.i1 +
                    m.i2;
  const double d2 = m.m2 * (m.lc2 * m.lc2 + m.l1 * m.lc2 * cos_theta2) + m.i2;
  const double d22 = m.m2 * m.lc2 * m.lc2 + m.i2;
  Eigen::Matrix2d M;
  M << d1, d2, d2, d22;
  return M;
}

Eigen::Vector2d bias_forces_at(const Model& m, const State& s, double sin_theta1,
                               double sin_theta2, double sin_theta12) {
  const double coupling = m.m2 * m.l1 * m.lc2;
  const double gravity2 = m.m2 * m.lc2 * m.g * sin_theta12;
  const double h1 = -coupling * s.dtheta2 * s.dtheta2 * sin_theta2 -
                    2.0 * coupling * s.dtheta2 * s.dtheta1 * sin_theta2 +
                    (m.m1 * m.lc1 + m.m2 * m.l1) * m.g * sin_theta1 + gravity2;
  const double h2 = coupling * s.dtheta1 * s.dtheta1 * sin_theta2 + gravity2;
  return {h1, h2};
}

}  // namespace

Eigen::Matrix2d mass_matrix(const Model& m, double theta2) {
  return mass_matrix_at(m, std::cos(theta2));
}

Eigen::Vector2d bias_forces(const Model& m, const State& s) {
  return bias_forces_at(m, s, std::sin(s.theta1), std::sin(s.theta2), std::sin(s.theta1 + s.theta2));
}

Eigen::Vector2d accelerations(const Model& m, const State& s, double torque) {
  // The RK4 engine's inner loop: two sin/cos pairs (which the compiler fuses into sincos
  // calls) and the angle-sum identity instead of a third call for sin(theta1 + theta2).
  const double sin1 = std::sin(s.theta1), cos1 = std::cos(s.theta1);
  const double sin2 = std::sin(s.theta2), cos2 = std::cos(s.theta2);
  const double sin12 = sin1 * cos2 + cos1 * sin2;
  const Eigen::Vector2d rhs = Eigen::Vector2d(0.0, torque) - bias_forces_at(m, s, sin1, sin2, sin12);
  return mass_matrix_at(m, cos2).inverse() * rhs;
}

Eigen::Vector2d accelerations_book(const Model& m, const State& s, double torque) {
  // Term by term as printed in Sutton & Barto (1998) Fig. 11.5, cos(x - pi/2) included.
  const double halfpi = kPi / 2.0;
  const double d1 = m.m1 * m.lc1 * m.lc1 +
                    m.m2 * (m.l1 * m.l1 + m.lc2 * m.lc2 + 2.0 * m.l1 * m.lc2 * std::cos(s.theta2)) +
                    m.i1 + m.i2;
  const double d2 = m.m2 * (m.lc2 * m.lc2 + m.l1 * m.lc2 * std::cos(s.theta2)) + m.i2;
  const double phi2 = m.m2 * m.lc2 * m.g * std::cos(s.theta1 + s.theta2 - halfpi);
  const double phi1 = -m.m2 * m.l1 * m.lc2 * s.dtheta2 * s.dtheta2 * std::sin(s.theta2) -
                      2.0 * m.m2 * m.l1 * m.lc2 * s.dtheta2 * s.dtheta1 * std::sin(s.theta2) +
                      (m.m1 * m.lc1 + m.m2 * m.l1) * m.g * std::cos(s.theta1 - halfpi) + phi2;
  const double dd2 = (torque + d2 / d1 * phi1 -
                      m.m2 * m.l1 * m.lc2 * s.dtheta1 * s.dtheta1 * std::sin(s.theta2) - phi2) /
                     (m.m2 * m.lc2 * m.lc2 + m.i2 - d2 * d2 / d1);
  const double dd1 = -(d2 * dd2 + phi1) / d1;
  return {dd1, dd2};
}

Eigen::Vector4d derivative(const Model& m, const Eigen::Vector4d& s, double torque) {
  const Eigen::Vector2d qdd = accelerations(m, State{s[0], s[1], s[2], s[3]}, torque);
  return {s[2], s[3], qdd[0], qdd[1]};
}

double energy(const Model& m, const State& s) {
  const Eigen::Matrix2d M = mass_matrix(m, s.theta2);
  const Eigen::Vector2d qd(s.dtheta1, s.dtheta2);
  const double kinetic = 0.5 * qd.dot(M * qd);
  const double potential = -(m.m1 * m.lc1 + m.m2 * m.l1) * m.g * std::cos(s.theta1) -
                           m.m2 * m.lc2 * m.g * std::cos(s.theta1 + s.theta2);
  return kinetic + potential;
}

double tip_height(const Model& m, const State& s) {
  return -m.l1 * std::cos(s.theta1) - m.l2 * std::cos(s.theta1 + s.theta2);
}

State clamp_rates(const Model& m, State s) {
  if (m.velocity_limits) {
    s.dtheta1 = std::clamp(s.dtheta1, -m.max_dtheta1, m.max_dtheta1);
    s.dtheta2 = std::clamp(s.dtheta2, -m.max_dtheta2, m.max_dtheta2);
  }
  return s;
}

}  // namespace testbed::acrobot
