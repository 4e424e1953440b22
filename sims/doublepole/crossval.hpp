#pragma once
// The double-pole cross-validation suite (`testbed crossval doublepole`): the RK4
// reference against mechanics it must obey, and ODE's bodies against the reference step
// by step. Each check is a measured statistic, its bound and where the bound comes from.
#include <vector>

#include "sims/check.hpp"
#include "sims/doublepole/params.hpp"
#include "sims/doublepole/state.hpp"

namespace testbed::doublepole {

// Energy of the cart and both rods (kinetic, with the rods' rotation, plus potential).
double energy(const Model& m, const State& s);
// Horizontal momentum of the cart and both rods.
double momentum(const Model& m, const State& s);

// The largest difference of the two engines' angles (rad) over `seconds` from `starts`,
// compared after every integration step, under the same pushes (+-10 N switching every
// 0.1 s); ODE takes `ode_substeps` steps per 0.01 s.
double pointwise_divergence(const std::vector<State>& starts, int ode_substeps, double seconds);

std::vector<Check> run_crossval();

}  // namespace testbed::doublepole
