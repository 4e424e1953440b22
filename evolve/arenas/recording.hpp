#pragma once
// Episodes played again with trajectory recording, for `testbed render` and --record:
// each as its evaluation played it (the same start, streams and policy), so the picture
// is of the episode that was scored.
#include <cstdint>
#include <span>
#include <string>

#include "evolve/distribution/evaluate.hpp"
#include "sims/acrobot/params.hpp"
#include "sims/acrobot/state.hpp"
#include "sims/doublepole/params.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/params.hpp"
#include "trajectory/acrobot.hpp"
#include "trajectory/doublepole.hpp"
#include "trajectory/keepaway.hpp"

namespace testbed {

// The keepaway baseline's policy for episode i of a batch, on the stream (seed, i, 1).
PolicyFactory keepaway_baseline_factory(keepaway::Baseline baseline, const keepaway::Params& params,
                                        std::uint64_t seed);

// Episode i of an evaluate_episodes batch (world stream (seed, i), policy make_policy(i));
// `label` names the policy in the trajectory.
keepaway::KeepawayTrajectory record_keepaway_episode(const keepaway::Params& params,
                                                     const PolicyFactory& make_policy,
                                                     std::uint64_t seed, std::size_t episode,
                                                     const std::string& label);
// An acrobot episode from `start` on the stream `rng`.
acrobot::AcrobotTrajectory record_acrobot_episode(const acrobot::Params& params, Policy& policy,
                                                  const acrobot::State& start, Rng rng,
                                                  const std::string& label);
// A double-pole episode from `start` (empty: the benchmark's).
doublepole::DoublePoleTrajectory record_doublepole_episode(const doublepole::Params& params,
                                                           Policy& policy,
                                                           std::span<const double> start,
                                                           const std::string& label);

}  // namespace testbed
