#pragma once
// The acrobot cross-validation suite: the ODE engine against the RK4 reference and both
// against analytic facts (spec section 8). Each check is a measured statistic, a bound
// and where the bound comes from. `testbed crossval acrobot` prints them; the GoogleTest
// suite asserts them group by group.
#include <string>
#include <vector>

#include "core/json_file.hpp"
#include "sims/check.hpp"

namespace testbed::acrobot {

using testbed::Check;
using testbed::to_json;

// Groups of the suite, each independent and deterministic.
std::vector<Check> equation_checks();      // golden values, mass matrix, RK4 order
std::vector<Check> equilibrium_checks();   // hanging state at rest in both engines
std::vector<Check> ode_state_checks();     // set/get round trip, energy at placement
std::vector<Check> energy_checks();        // conservation and balance, both engines
std::vector<Check> pointwise_checks();     // short-horizon agreement, ODE convergence
std::vector<Check> period_checks();        // small-oscillation periods
std::vector<Check> ensemble_checks();      // pump time-to-goal ensembles + discriminates

std::vector<Check> run_crossval();  // every group, in the order above

}  // namespace testbed::acrobot
