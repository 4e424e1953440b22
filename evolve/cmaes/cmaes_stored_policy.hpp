#pragma once
// A CMA-ES network as a policy file stores it (evolve/play/stored_policy.hpp): its shape and
// weights (network.hpp).
#include <memory>

#include "evolve/cmaes/network.hpp"
#include "evolve/play/stored_policy.hpp"

namespace testbed::cmaes {

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const Network> net);

}  // namespace testbed::cmaes
