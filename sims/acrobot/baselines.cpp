#include "sims/acrobot/baselines.hpp"

#include <string>

#include "core/error.hpp"

namespace testbed::acrobot {

int baseline_action(Baseline b, const State& s, Rng& rng) {
  switch (b) {
    case Baseline::pump:
      // tau = -sign(dtheta1) pumps energy in; +sign never reaches the goal (spec §7).
      return s.dtheta1 < 0.0 ? 2 : 0;  // +1 N m when moving clockwise, else -1
    case Baseline::zero:
      return 1;
    case Baseline::random:
      return static_cast<int>(rng.below(3));
  }
  return 1;
}

}  // namespace testbed::acrobot
