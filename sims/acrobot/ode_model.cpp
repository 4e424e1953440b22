#include "sims/acrobot/ode_model.hpp"

#include <cmath>

namespace testbed::acrobot {

namespace {
// Hinge axis (0, -1, 0): in the x-z plane with z up, counter-clockwise as seen with x to
// the right is a positive rotation about -y, so ODE's hinge angles are S&B's theta1, theta2.
constexpr dReal kAxisY = -1.0;

void set_mass(dBodyID body, double mass, double inertia) {
  dMass m;
  // Centre of mass at the body origin (dBodySetMass requires it); isotropic inertia, of
  // which only the component about the hinge axis matters. Not derived from a shape:
  // dMassSetCapsuleTotal would give a uniform rod's m l^2 / 12, not I = 1 (spec section 6).
  dMassSetParameters(&m, mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(body, &m);
}

double body_energy_of(dBodyID b, double mass, double inertia, double g) {
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* w = dBodyGetAngularVel(b);
  const dReal* p = dBodyGetPosition(b);
  const double kinetic = 0.5 * mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
                         0.5 * inertia * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  return kinetic + mass * g * p[2];
}
}  // namespace

OdeAcrobot::OdeAcrobot(const Model& model) : model_(model), world_(model.g) {
  // Build in the hanging pose: the hinges take their zero angle from the pose at setup.
  link1_ = dBodyCreate(world_.id());
  set_mass(link1_, model.m1, model.i1);
  dBodySetPosition(link1_, 0, 0, -model.lc1);
  link2_ = dBodyCreate(world_.id());
  set_mass(link2_, model.m2, model.i2);
  dBodySetPosition(link2_, 0, 0, -(model.l1 + model.lc2));

  shoulder_ = dJointCreateHinge(world_.id(), nullptr);
  dJointAttach(shoulder_, link1_, nullptr);
  dJointSetHingeAnchor(shoulder_, 0, 0, 0);
  dJointSetHingeAxis(shoulder_, 0, kAxisY, 0);

  elbow_ = dJointCreateHinge(world_.id(), nullptr);
  dJointAttach(elbow_, link2_, link1_);
  dJointSetHingeAnchor(elbow_, 0, 0, -model.l1);
  dJointSetHingeAxis(elbow_, 0, kAxisY, 0);
}

void OdeAcrobot::place(const State& s) {
  const double a1 = s.theta1;
  const double a2 = s.theta1 + s.theta2;
  const double w1 = s.dtheta1;
  const double w2 = s.dtheta1 + s.dtheta2;
  const Model& m = model_;
  dMatrix3 R;

  dRFromAxisAndAngle(R, 0, kAxisY, 0, a1);
  dBodySetRotation(link1_, R);
  dBodySetPosition(link1_, m.lc1 * std::sin(a1), 0, -m.lc1 * std::cos(a1));
  dBodySetLinearVel(link1_, m.lc1 * w1 * std::cos(a1), 0, m.lc1 * w1 * std::sin(a1));
  dBodySetAngularVel(link1_, 0, kAxisY * w1, 0);

  dRFromAxisAndAngle(R, 0, kAxisY, 0, a2);
  dBodySetRotation(link2_, R);
  const double ex = m.l1 * std::sin(a1), ez = -m.l1 * std::cos(a1);
  const double evx = m.l1 * w1 * std::cos(a1), evz = m.l1 * w1 * std::sin(a1);
  dBodySetPosition(link2_, ex + m.lc2 * std::sin(a2), 0, ez - m.lc2 * std::cos(a2));
  dBodySetLinearVel(link2_, evx + m.lc2 * w2 * std::cos(a2), 0, evz + m.lc2 * w2 * std::sin(a2));
  dBodySetAngularVel(link2_, 0, kAxisY * w2, 0);
}

State OdeAcrobot::read() const {
  State s;
  s.theta1 = wrap_angle(dJointGetHingeAngle(shoulder_));
  s.theta2 = wrap_angle(dJointGetHingeAngle(elbow_));
  read_rates(s.dtheta1, s.dtheta2);
  return s;
}

void OdeAcrobot::read_rates(double& dtheta1, double& dtheta2) const {
  dtheta1 = dJointGetHingeAngleRate(shoulder_);
  dtheta2 = dJointGetHingeAngleRate(elbow_);
}

double OdeAcrobot::body_energy() const {
  return body_energy_of(link1_, model_.m1, model_.i1, model_.g) +
         body_energy_of(link2_, model_.m2, model_.i2, model_.g);
}

double OdeAcrobot::elbow_drift() const {
  dVector3 a, b;
  dJointGetHingeAnchor(elbow_, a);   // the elbow as link 2 sees it
  dJointGetHingeAnchor2(elbow_, b);  // the elbow as link 1 sees it
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace testbed::acrobot
