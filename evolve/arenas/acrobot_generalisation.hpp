#pragma once
// Seed 001's acrobot test of a policy: one episode from hanging and one from each of the
// 100 generalisation starts; a start counts as solved when the goal is reached within
// 20 s of simulated time. Shared by `testbed eval` and the training champion protocol.
#include <functional>
#include <memory>

#include "evolve/play/policy.hpp"
#include "sims/acrobot/params.hpp"
#include "sims/task.hpp"

namespace testbed {

struct GeneralisationResult {
  Outcome hanging;
  int solved = 0;   // of the 100 starts, within 20 s
  int reached = 0;  // of the 100 starts, at all
  double mean_time_s = 0.0;  // over the starts reached
  double solved_share() const { return solved / 100.0; }
};

// `make_policy` gives a fresh policy for each episode.
GeneralisationResult acrobot_generalisation(const acrobot::Params& params,
                                            const std::function<std::unique_ptr<Policy>()>& make_policy);

}  // namespace testbed
