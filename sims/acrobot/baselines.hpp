#pragma once
// Hand-written acrobot policies for demos, tests and cross-validation.
#include <optional>
#include <string_view>

#include "core/named_enum.hpp"
#include "core/rng.hpp"
#include "sims/acrobot/state.hpp"

namespace testbed::acrobot {

enum class Baseline {
  pump,    // bang-bang energy pump: torque -sign(dtheta1), -1 when dtheta1 = 0
  zero,    // no torque
  random,  // each action with probability 1/3
};

// The baselines by name, in Baseline's order: what the command line and configs call them.
inline constexpr NamedEnum<Baseline, 3> kBaselines({"pump", "zero", "random"});

// Action index in [0, 3) (see torque_of_action).
int baseline_action(Baseline b, const State& s, Rng& rng);

}  // namespace testbed::acrobot
