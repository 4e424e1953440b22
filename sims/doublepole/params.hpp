#pragma once
// Parameters of double-pole balancing (docs/doublepole.md): a cart on a 4.8 m track with
// two poles hinged on it, Wieland's (1991) equations with the constants of the NEAT
// paper's benchmark (Stanley & Miikkulainen 2002, EC 10(2); the physics of Gomez's code,
// which NEAT 1.2.1 ships: 0.01 s Runge-Kutta steps, two per decision).
#include <cmath>
#include <string_view>

#include "sims/doublepole/state.hpp"

namespace testbed {
class ConfigReader;
}

namespace testbed::doublepole {

struct Model {
  double cart_mass = 1.0;        // kg
  double pole1_mass = 0.1;       // kg
  double pole1_half = 0.5;       // m, half the long pole's length
  double pole2_mass = 0.01;      // kg
  double pole2_half = 0.05;      // m, half the short pole's length
  double g = 9.8;                // m/s^2
  double hinge_friction = 2e-6;  // mu_p, N m s per pole hinge
  // mu_c, N: Wieland's Coulomb friction of the cart on the track. NEAT's and ESP's code
  // declare 0.0005 but never apply it, so the benchmark's numbers are without it: 0 here.
  double cart_friction = 0.0;
};

enum class EngineKind { rk4, ode };
std::string_view engine_name(EngineKind e);

struct Params {
  Model model;
  EngineKind engine = EngineKind::rk4;
  // true: the observation holds the three velocities (Markov, "DPV"); false: positions
  // only, and fitness is Gruau's damping fitness ("DPNV").
  bool velocities = true;
  double force_n = 10.0;  // the largest push, either way
  // Actions: force_levels pushes evenly spaced over [-force_n, force_n]; 2 is bang-bang.
  int force_levels = 2;
  double step_s = 0.01;        // one integration step
  int steps_per_decision = 2;  // a decision every 0.02 s
  int ode_substeps = 10;       // ODE steps per integration step
  int max_decisions = 100000;  // "balanced": 100 000 decisions, 33 min simulated
  double track_limit_m = 2.4;
  double failure_angle = 0.628329;  // 36 degrees, either pole
  double start_angle = 0.07;        // the long pole's start tilt, rad (4 degrees)

  double decision_interval_s() const { return step_s * steps_per_decision; }
  // Past the track's end or either pole past the failure angle: the episode has failed.
  bool outside(const State& s) const {
    return std::abs(s.x) > track_limit_m || std::abs(s.theta1) > failure_angle ||
           std::abs(s.theta2) > failure_angle;
  }
  double force_of_action(int a) const {
    return force_levels == 1 ? 0.0 : -force_n + 2.0 * force_n * a / (force_levels - 1);
  }
};

// Reads doublepole.velocities, doublepole.engine, doublepole.force_levels,
// doublepole.max_decisions, doublepole.ode_substeps and doublepole.cart_friction.
Params read_params(ConfigReader& config);

}  // namespace testbed::doublepole
