#pragma once
// A frozen Sarsa value function as a policy file stores it (evolve/play/stored_policy.hpp).
#include <memory>

#include "evolve/play/stored_policy.hpp"
#include "evolve/sarsa/sarsa_model.hpp"

namespace testbed::sarsa {

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const Model> model);

}  // namespace testbed::sarsa
