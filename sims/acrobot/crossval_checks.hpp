#pragma once
// The measurements behind the cross-validation suite (spec section 8). Each returns a
// statistic; crossval.cpp pairs it with its bound and the bound's source. Everything runs
// with the velocity limits off unless it says otherwise: saturating the rates is not part
// of the mechanics being compared, and it would break energy conservation.
#include <vector>

#include "sims/acrobot/params.hpp"
#include "sims/acrobot/state.hpp"

namespace testbed::acrobot::xv {

// Params with a hand-set timing (case 0): `steps` integration steps of
// decision_interval / steps, and `ode_substeps` ODE steps per integration step.
Params timing(EngineKind engine, double decision_interval_s, int steps, int ode_substeps,
              bool velocity_limits = false, double lc = 0.5);

// Max |difference| between RK4 at dt = 0.2 (one step per decision, Gymnasium's setup) and
// the golden states of spec section 5.
double gym_golden_error();
// Max |mass-matrix form - book closed form| of the accelerations over random states,
// relative to the largest acceleration seen.
double mass_matrix_vs_book_error(int samples);
// err(h) / err(h/2) of RK4 at t = 1 s from (pi/2, 0) at rest, tau = 0, h = 0.05.
double rk4_order_ratio();
// |thetadd| of the reference equations at the seed's hanging state (1.5 pi converted).
double rk4_hanging_acceleration();
// max |theta|, |dtheta| of the ODE acrobot after `seconds` from the seed's hanging state.
double ode_hanging_drift(double seconds);
// Max |get(set(s)) - s| over random states (angles compared wrapped).
double ode_roundtrip_error(int samples);
// Max |ODE body energy - analytic E| right after placing random states.
double ode_energy_at_placement_error(int samples);

// The rest starts of the energy checks: theta1 in {0, pi/4, pi/2, -pi/4, -pi/2, 3pi/4}
// and (pi/2, pi/2).
std::vector<State> energy_starts();
struct EnergyStats {
  double drift = 0.0;    // max |E(t) - E(0)| with tau = 0
  double balance = 0.0;  // max |E(t) - E(0) - sum tau dtheta2| with the square torque
};
// Over the energy starts and `seconds` of simulated time.
EnergyStats energy_stats(const Params& p, double seconds);

// The square torque of spec section 7: +1 N m for 1 s, then -1 N m for 1 s, repeating.
double square_torque(double t);

// Starts for the pointwise checks.
std::vector<State> rest_circle_starts(int n);  // theta1 evenly on the full circle
std::vector<State> moving_starts(int n, double max_rate);  // angles uniform, |rates| <= max
// Max wrapped |theta_ode - theta_rk4| (both angles) over `seconds` with the square torque,
// compared after every integration step; RK4 runs at the same integration step.
double pointwise_divergence(const std::vector<State>& starts, double integration_step_s,
                            int ode_substeps, double seconds);
// err(h_ode) / err(h_ode / 2) of the 1 s pointwise divergence over the rest-circle starts.
double ode_convergence_ratio(double h_ode);

// Periods (s) of the two linearised modes at the hanging equilibrium, slow mode first.
std::vector<double> linearised_periods(const Model& m);
// Relative error of the measured small-oscillation period of `mode` (0 or 1): 0.01 rad
// peak in that mode, tau = 0, 40 s, upward zero crossings of theta1.
double small_oscillation_period_error(const Params& p, int mode);

struct EnsembleStats {
  int solved = 0;          // of the 100 generalisation starts, goal within 20 s
  int reached = 0;         // goal reached at all within max_decisions
  // Mean time to goal over the starts that reached it. (Spec section 7's figures are this
  // mean: e.g. ODE at 0.05 s averages 29.3 s although only 28 starts finish within 20 s.)
  double mean_time_s = 0;
  int hanging_decisions = 0;
};
// The pump policy from the 100 generalisation starts and from hanging.
EnsembleStats pump_ensemble(const Params& p);

}  // namespace testbed::acrobot::xv
