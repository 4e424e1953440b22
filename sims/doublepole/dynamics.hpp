#pragma once
// The reference model: Wieland's equations of a cart with two poles hinged on it, each a
// uniform rod, integrated by classical fourth-order Runge-Kutta. For pole i (mass m_i,
// half-length l_i, angle theta_i from the vertical, g = 9.8 downwards):
//   effective mass   m~_i = m_i (1 - 3/4 cos^2 theta_i)
//   effective force  F~_i = m_i l_i dtheta_i^2 sin theta_i
//                           + 3/4 m_i cos theta_i (mu_p dtheta_i / (m_i l_i) - g sin theta_i)
//   cart             ddx = (F - mu_c sgn(dx) + sum F~_i) / (M + sum m~_i)
//   pole             ddtheta_i = -3 / (4 l_i) (ddx cos theta_i - g sin theta_i
//                                               + mu_p dtheta_i / (m_i l_i))
// which are exact for rigid rods (the ODE model cross-validates them: crossval.hpp).
#include "sims/doublepole/params.hpp"
#include "sims/doublepole/state.hpp"

namespace testbed::doublepole {

// d/dt of the state under a constant push `force` (N, +x).
State derivative(const Model& m, const State& s, double force);

// One RK4 step of h seconds with the push held constant.
State rk4_step(const Model& m, const State& s, double force, double h);

}  // namespace testbed::doublepole
