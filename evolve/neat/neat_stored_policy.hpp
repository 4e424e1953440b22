#pragma once
// A NEAT genome as a policy file stores it (evolve/play/stored_policy.hpp), with how its
// network reads the observation, picks the action and what its bias sensor holds.
#include <memory>

#include "evolve/neat/genome.hpp"
#include "evolve/neat/neat_policy.hpp"
#include "evolve/play/stored_policy.hpp"

namespace testbed::neat {

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const Genome> genome,
                                                  const Wiring& wiring);

}  // namespace testbed::neat
