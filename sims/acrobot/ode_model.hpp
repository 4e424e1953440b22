#pragma once
// The acrobot as ODE bodies and hinges (spec section 6), without any task logic: the
// engine wraps it, and the benchmark steps it raw to measure the engine's overhead.
// Internal to sims/acrobot: nothing outside includes ODE headers.
#include "sims/acrobot/params.hpp"
#include "sims/acrobot/state.hpp"
#include "sims/ode_world.hpp"

namespace testbed::acrobot {

class OdeAcrobot {
 public:
  explicit OdeAcrobot(const Model& model);
  OdeAcrobot(const OdeAcrobot&) = delete;
  OdeAcrobot& operator=(const OdeAcrobot&) = delete;

  // Places both bodies for a state: orientations, centres of mass by forward kinematics,
  // and the matching linear and angular velocities.
  void place(const State& s);
  // Joint angles (wrapped to (-pi, pi]) and rates as ODE's hinges report them.
  State read() const;
  // Joint rates only (cheaper than read()).
  void read_rates(double& dtheta1, double& dtheta2) const;
  // Applies the elbow torque and takes one dWorldStep of h seconds. The torque must be
  // added before every step: ODE clears force accumulators after each.
  void step(double torque, double h) {
    dJointAddHingeTorque(elbow_, torque);
    dWorldStep(world_.id(), h);
  }
  // Kinetic + potential energy computed from the bodies' own state.
  double body_energy() const;
  // Distance between where the two links put the elbow: the constraint drift.
  double elbow_drift() const;

 private:
  Model model_;
  OdeWorld world_;
  dBodyID link1_, link2_;
  dJointID shoulder_, elbow_;
};

}  // namespace testbed::acrobot
