#pragma once
// A frozen Sarsa value function as a policy file stores it (evolve/stored_policy.hpp).
#include <memory>

#include "evolve/sarsa/sarsa_model.hpp"
#include "evolve/stored_policy.hpp"

namespace testbed::sarsa {

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const Model> model);

}  // namespace testbed::sarsa
