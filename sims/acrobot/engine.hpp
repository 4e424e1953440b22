#pragma once
// The two acrobot engines behind one interface: "rk4" integrates the reference equations
// (dynamics.hpp) with classical RK4; "ode" steps the same robot built from ODE bodies and
// hinges (spec section 6). Both saturate the joint rates after each integration step when
// the model's velocity limits are on, so they differ only in how they integrate.
#include <memory>

#include "sims/acrobot/params.hpp"
#include "sims/acrobot/state.hpp"

namespace testbed::acrobot {

class Engine {
 public:
  virtual ~Engine() = default;
  virtual void set_state(const State& s) = 0;
  // Angles wrapped to (-pi, pi].
  virtual State state() const = 0;
  // Advances one integration step (params.integration_step_s()) at constant torque.
  virtual void step(double torque) = 0;
  // Mechanical energy of what the engine simulates (ODE: from the bodies themselves).
  virtual double body_energy() const = 0;
};

std::unique_ptr<Engine> make_engine(const Params& params);

}  // namespace testbed::acrobot
