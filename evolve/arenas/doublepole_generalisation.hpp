#pragma once
// The double-pole benchmark's tests of one controller (sims/doublepole/episode.hpp): the
// long test from the standard start and the generalisation test. The arena runs them on
// each generation's best; `testbed eval` on a saved policy.
#include <functional>
#include <memory>

#include "evolve/play/policy.hpp"
#include "sims/doublepole/params.hpp"

namespace testbed {

// Decisions balanced from the standard start, up to doublepole::kLongTest.
int doublepole_long_test(const doublepole::Params& params, Policy& policy);
// How many of the 625 generalisation starts the policy balances for 1 000 decisions; a
// fresh policy from `make` for each (a recurrent network must not carry one episode's
// state into the next).
int doublepole_generalisation(const doublepole::Params& params,
                              const std::function<std::unique_ptr<Policy>()>& make);

}  // namespace testbed
