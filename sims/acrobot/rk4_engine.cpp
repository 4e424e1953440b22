#include "sims/acrobot/rk4_engine.hpp"

#include "sims/acrobot/dynamics.hpp"

namespace testbed::acrobot {

Eigen::Vector4d rk4_step(const Model& m, const Eigen::Vector4d& s, double torque, double h) {
  const Eigen::Vector4d k1 = derivative(m, s, torque);
  const Eigen::Vector4d k2 = derivative(m, s + 0.5 * h * k1, torque);
  const Eigen::Vector4d k3 = derivative(m, s + 0.5 * h * k2, torque);
  const Eigen::Vector4d k4 = derivative(m, s + h * k3, torque);
  return s + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

Rk4Engine::Rk4Engine(const Params& params)
    : model_(params.model), h_(params.integration_step_s()) {}

void Rk4Engine::set_state(const State& s) {
  const State w = s.wrapped();
  s_ = {w.theta1, w.theta2, w.dtheta1, w.dtheta2};
}

State Rk4Engine::state() const { return State{s_[0], s_[1], s_[2], s_[3]}; }

namespace {
// Only sin and cos of the angles enter the dynamics, so wrapping is cosmetic; doing it
// after every step keeps the angles small, as Gymnasium does. The range test skips the
// (slow) remainder in the common case.
double keep_wrapped(double a) { return (a > kPi || a <= -kPi) ? wrap_angle(a) : a; }
}  // namespace

void Rk4Engine::step(double torque) {
  s_ = rk4_step(model_, s_, torque, h_);
  s_[0] = keep_wrapped(s_[0]);
  s_[1] = keep_wrapped(s_[1]);
  const State next = clamp_rates(model_, State{s_[0], s_[1], s_[2], s_[3]});
  s_[2] = next.dtheta1;
  s_[3] = next.dtheta2;
}

double Rk4Engine::body_energy() const { return energy(model_, state()); }

}  // namespace testbed::acrobot
