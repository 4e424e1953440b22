#pragma once
// The double pole as ODE bodies: a cart on a slider joint along x, and two uniform rods,
// each on a hinge about y anchored at the cart's centre. Hinge friction is a torque pair
// -mu_p dtheta between rod and cart; the cart's track friction a force. Internal to
// sims/doublepole: nothing outside includes ODE headers.
#include "sims/doublepole/params.hpp"
#include "sims/doublepole/state.hpp"
#include "sims/ode_world.hpp"

namespace testbed::doublepole {

class OdeDoublePole {
 public:
  OdeDoublePole(const Model& model, int substeps);
  OdeDoublePole(const OdeDoublePole&) = delete;
  OdeDoublePole& operator=(const OdeDoublePole&) = delete;

  // Places the bodies for a state (rotations, centres of mass, velocities).
  void place(const State& s);
  State read() const;
  // `substeps` dWorldSteps making up h seconds, the push and frictions added before each.
  void step(double force, double h);

 private:
  Model model_;
  int substeps_;
  OdeWorld world_;
  dBodyID cart_, pole1_, pole2_;
  dJointID slider_, hinge1_, hinge2_;
};

}  // namespace testbed::doublepole
