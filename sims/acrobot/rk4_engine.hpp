#pragma once
#include <Eigen/Core>

#include "sims/acrobot/engine.hpp"

namespace testbed::acrobot {

// One classical fourth-order Runge-Kutta step of length h at constant torque.
Eigen::Vector4d rk4_step(const Model& m, const Eigen::Vector4d& s, double torque, double h);

class Rk4Engine final : public Engine {
 public:
  explicit Rk4Engine(const Params& params);
  void set_state(const State& s) override;
  State state() const override;
  void step(double torque) override;
  double body_energy() const override;

 private:
  Model model_;
  double h_;
  Eigen::Vector4d s_ = Eigen::Vector4d::Zero();
};

}  // namespace testbed::acrobot
