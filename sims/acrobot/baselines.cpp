#include "sims/acrobot/baselines.hpp"

#include <string>

#include "core/error.hpp"

namespace testbed::acrobot {

std::optional<Baseline> find_baseline(std::string_view name) {
  if (name == "pump") return Baseline::pump;
  if (name == "zero") return Baseline::zero;
  if (name == "random") return Baseline::random;
  return std::nullopt;
}

Baseline parse_baseline(std::string_view name, std::string_view what) {
  if (const std::optional<Baseline> b = find_baseline(name)) return *b;
  throw UsageError(std::string(what) + ": unknown policy '" + std::string(name) +
                   "' (allowed: pump, zero, random)");
}

std::string_view baseline_name(Baseline b) {
  switch (b) {
    case Baseline::pump:
      return "pump";
    case Baseline::zero:
      return "zero";
    case Baseline::random:
      return "random";
  }
  return "?";
}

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
