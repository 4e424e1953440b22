#pragma once
// The reference equations of motion (spec section 1), written in mass-matrix form
//   M(q) qdd = tau_vec - h(q, qd),   tau_vec = (0, tau),
// with Eigen fixed-size types, plus the closed-form expressions of Sutton & Barto's
// Fig. 11.5 (used to check the mass-matrix form) and the task's energy and goal test.
#include <Eigen/Core>

#include "sims/acrobot/params.hpp"
#include "sims/acrobot/state.hpp"

namespace testbed::acrobot {

Eigen::Matrix2d mass_matrix(const Model& m, double theta2);
// Coriolis, centrifugal and gravity terms h(q, qd).
Eigen::Vector2d bias_forces(const Model& m, const State& s);
// (thetadd1, thetadd2) from the mass-matrix form.
Eigen::Vector2d accelerations(const Model& m, const State& s, double torque);
// (thetadd1, thetadd2) from the book's closed-form expressions [SB Fig. 11.5].
Eigen::Vector2d accelerations_book(const Model& m, const State& s, double torque);

// Time derivative of (theta1, theta2, dtheta1, dtheta2).
Eigen::Vector4d derivative(const Model& m, const Eigen::Vector4d& s, double torque);

// Total mechanical energy (J), potential measured from the hand joint.
double energy(const Model& m, const State& s);
// Height of the tip above the hand joint (m).
double tip_height(const Model& m, const State& s);
// The goal [SB]: the tip more than one link length (l1) above the hand joint.
inline bool goal_reached(const Model& m, const State& s) { return tip_height(m, s) > m.l1; }

// Saturates the joint rates when the model's velocity limits are on.
State clamp_rates(const Model& m, State s);

}  // namespace testbed::acrobot
