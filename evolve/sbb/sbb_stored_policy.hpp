#pragma once
// An SBB host hierarchy as a policy file stores it (evolve/play/stored_policy.hpp).
#include <memory>

#include "evolve/play/stored_policy.hpp"
#include "evolve/sbb/policy_model.hpp"

namespace testbed::sbb {

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const PolicyModel> model);

}  // namespace testbed::sbb
