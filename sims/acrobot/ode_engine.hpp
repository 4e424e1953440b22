#pragma once
#include <memory>

#include "sims/acrobot/engine.hpp"

namespace testbed::acrobot {

class OdeAcrobot;

// ODE 0.16 (double), dWorldStep, ode_substeps world steps per integration step.
class OdeEngine final : public Engine {
 public:
  explicit OdeEngine(const Params& params);
  ~OdeEngine() override;
  void set_state(const State& s) override;
  State state() const override;
  void step(double torque) override;
  double body_energy() const override;
  double elbow_drift() const;

 private:
  Model model_;
  int substeps_;
  double h_ode_;
  std::unique_ptr<OdeAcrobot> ode_;
};

}  // namespace testbed::acrobot
