#include "sims/keepaway/baselines.hpp"

#include <string>

#include "core/error.hpp"
#include "sims/keepaway/state_vars.hpp"
#include "sims/keepaway/vec2.hpp"

namespace testbed::keepaway {

int baseline_action(Baseline b, std::span<const double> state, const Params& p, Rng& rng) {
  switch (b) {
    case Baseline::random: return static_cast<int>(rng.below(static_cast<std::uint64_t>(p.keepers)));
    case Baseline::always_hold: return 0;
    case Baseline::hand_coded: break;
  }
  const StateLayout at(p);
  if (state[static_cast<std::size_t>(at.dist_to_takers)] > kHandCodedHoldRadius) return 0;
  int best = 0;
  double best_score = kHandCodedAlpha;
  for (int k = 0; k < p.keepers - 1; ++k) {
    const double dist = state[static_cast<std::size_t>(at.teammate_min_taker_dist + k)];
    const double angle_deg = state[static_cast<std::size_t>(at.teammate_min_taker_angle + k)] * kRadToDeg;
    const double score = kHandCodedBeta * dist + angle_deg;
    if (score > best_score) {
      best_score = score;
      best = k + 1;
    }
  }
  return best;
}

}  // namespace testbed::keepaway
