#pragma once
// The framework's baseline keeper policies ([FW] HandCodedAgent.cc, spec section 7),
// functions of the state vector.
#include <optional>
#include <span>
#include <string_view>

#include "core/named_enum.hpp"
#include "core/rng.hpp"
#include "sims/keepaway/params.hpp"

namespace testbed::keepaway {

enum class Baseline { random, always_hold, hand_coded };

// The baselines by name, in Baseline's order: what the command line and configs call them.
inline constexpr NamedEnum<Baseline, 3> kBaselines({"random", "always-hold", "hand-coded"});

// Hand-coded constants [AB05]: hold when the nearest taker is farther than 5 m; else
// hold scores alpha = 90, a pass to Ki scores beta * min_j dist(Ki, Tj) [m] +
// min_j ang(Ki, K1, Tj) [degrees] with beta = 4.
inline constexpr double kHandCodedHoldRadius = 5.0;
inline constexpr double kHandCodedAlpha = 90.0;
inline constexpr double kHandCodedBeta = 4.0;

// Action in [0, K): 0 = hold, a = pass to the a-th nearest teammate.
int baseline_action(Baseline b, std::span<const double> state, const Params& p, Rng& rng);

}  // namespace testbed::keepaway
