#pragma once
// A NEAT genome as a policy file stores it (evolve/stored_policy.hpp), with how its
// network reads the observation and picks the action.
#include <memory>

#include "evolve/neat/genome.hpp"
#include "evolve/neat/neat_policy.hpp"
#include "evolve/stored_policy.hpp"

namespace testbed::neat {

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const Genome> genome,
                                                  Encoding encoding, Decoding decoding,
                                                  int num_actions);

}  // namespace testbed::neat
