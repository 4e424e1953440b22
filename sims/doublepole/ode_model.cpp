#include "sims/doublepole/ode_model.hpp"

#include <cmath>

#include "core/math.hpp"

namespace testbed::doublepole {

namespace {

// A uniform rod of length 2 l has I = m (2 l)^2 / 12 = m l^2 / 3 about its centre; only
// the component about the hinge axis matters (the hinge holds the others).
void set_rod_mass(dBodyID body, double mass, double half) {
  dMass m;
  const double i = mass * half * half / 3.0;
  dMassSetParameters(&m, mass, 0, 0, 0, i, i, i, 0, 0, 0);
  dBodySetMass(body, &m);
}

void place_pole(dBodyID body, double half, const State& cart, double theta, double dtheta) {
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 1, 0, theta);  // about +y: the top leans towards +x
  dBodySetRotation(body, r);
  dBodySetPosition(body, cart.x + half * std::sin(theta), 0, half * std::cos(theta));
  dBodySetLinearVel(body, cart.dx + half * dtheta * std::cos(theta), 0,
                    -half * dtheta * std::sin(theta));
  dBodySetAngularVel(body, 0, dtheta, 0);
}

}  // namespace

OdeDoublePole::OdeDoublePole(const Model& model, int substeps)
    : model_(model), substeps_(substeps), world_(model.g) {
  // Built upright at rest: the hinges take their zero angle from this pose.
  cart_ = dBodyCreate(world_.id());
  dMass m;
  dMassSetBoxTotal(&m, model.cart_mass, 0.5, 0.3, 0.2);
  dBodySetMass(cart_, &m);
  pole1_ = dBodyCreate(world_.id());
  set_rod_mass(pole1_, model.pole1_mass, model.pole1_half);
  dBodySetPosition(pole1_, 0, 0, model.pole1_half);
  pole2_ = dBodyCreate(world_.id());
  set_rod_mass(pole2_, model.pole2_mass, model.pole2_half);
  dBodySetPosition(pole2_, 0, 0, model.pole2_half);

  slider_ = dJointCreateSlider(world_.id(), nullptr);
  dJointAttach(slider_, cart_, nullptr);
  dJointSetSliderAxis(slider_, 1, 0, 0);
  hinge1_ = dJointCreateHinge(world_.id(), nullptr);
  dJointAttach(hinge1_, pole1_, cart_);
  dJointSetHingeAnchor(hinge1_, 0, 0, 0);
  dJointSetHingeAxis(hinge1_, 0, 1, 0);
  hinge2_ = dJointCreateHinge(world_.id(), nullptr);
  dJointAttach(hinge2_, pole2_, cart_);
  dJointSetHingeAnchor(hinge2_, 0, 0, 0);
  dJointSetHingeAxis(hinge2_, 0, 1, 0);
}

void OdeDoublePole::place(const State& s) {
  dMatrix3 identity;
  dRSetIdentity(identity);
  dBodySetRotation(cart_, identity);
  dBodySetPosition(cart_, s.x, 0, 0);
  dBodySetLinearVel(cart_, s.dx, 0, 0);
  dBodySetAngularVel(cart_, 0, 0, 0);
  place_pole(pole1_, model_.pole1_half, s, s.theta1, s.dtheta1);
  place_pole(pole2_, model_.pole2_half, s, s.theta2, s.dtheta2);
}

State OdeDoublePole::read() const {
  State s;
  s.x = dBodyGetPosition(cart_)[0];
  s.dx = dBodyGetLinearVel(cart_)[0];
  s.theta1 = dJointGetHingeAngle(hinge1_);
  s.dtheta1 = dJointGetHingeAngleRate(hinge1_);
  s.theta2 = dJointGetHingeAngle(hinge2_);
  s.dtheta2 = dJointGetHingeAngleRate(hinge2_);
  return s;
}

void OdeDoublePole::step(double force, double h) {
  const double dt = h / substeps_;
  for (int i = 0; i < substeps_; ++i) {
    // ODE clears forces after every step: the push and the frictions go in before each.
    const double dx = dBodyGetLinearVel(cart_)[0];
    dBodyAddForce(cart_, force - model_.cart_friction * sign(dx), 0, 0);
    dJointAddHingeTorque(hinge1_, -model_.hinge_friction * dJointGetHingeAngleRate(hinge1_));
    dJointAddHingeTorque(hinge2_, -model_.hinge_friction * dJointGetHingeAngleRate(hinge2_));
    dWorldStep(world_.id(), dt);
  }
}

}  // namespace testbed::doublepole
