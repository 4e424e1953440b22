#pragma once
// Hand-written acrobot policies for demos, tests and cross-validation.
#include <optional>
#include <string_view>

#include "core/rng.hpp"
#include "sims/acrobot/state.hpp"

namespace testbed::acrobot {

enum class Baseline {
  pump,    // bang-bang energy pump: torque -sign(dtheta1), -1 when dtheta1 = 0
  zero,    // no torque
  random,  // each action with probability 1/3
};

// The baseline called `name`, if there is one.
std::optional<Baseline> find_baseline(std::string_view name);
// Parses "pump" | "zero" | "random"; throws UsageError naming `what` and the choices.
Baseline parse_baseline(std::string_view name, std::string_view what);
std::string_view baseline_name(Baseline b);

// Action index in [0, 3) (see torque_of_action).
int baseline_action(Baseline b, const State& s, Rng& rng);

}  // namespace testbed::acrobot
