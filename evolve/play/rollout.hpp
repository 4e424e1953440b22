#pragma once
// Runs one episode of a task with a policy: the loop every evaluator shares.
#include <cstdint>
#include <functional>
#include <span>

#include "evolve/play/policy.hpp"
#include "sims/task.hpp"

namespace testbed {

// Called after every decision with the episode (for progress and tracing).
using DecisionObserver = std::function<void(const Episode&)>;

// Resets `episode` from (start, rng), asks `policy` at every decision point until the
// episode ends, and returns its outcome. Throws std::out_of_range when the policy returns
// an action outside [0, episode.num_actions()).
Outcome rollout(Episode& episode, Policy& policy, std::span<const double> start, Rng rng,
                const DecisionObserver& observer = {});

}  // namespace testbed
