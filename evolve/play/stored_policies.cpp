#include "evolve/play/stored_policy.hpp"

#include "core/registry.hpp"

namespace testbed {

namespace {
// Formats are found by their learner's name, the policy file's "algorithm".
using Formats = Registry<StoredPolicyFormat, &StoredPolicyFormat::algorithm>;
#define TESTBED_POLICY_FORMAT(name, Name, id) &k##Name##PolicyFormat,
TESTBED_LIST_REGISTRY(Formats, formats, TESTBED_LEARNERS, TESTBED_POLICY_FORMAT)
#undef TESTBED_POLICY_FORMAT
}  // namespace

// Every learner of evolve/play/learner_list.hpp, in its order.
const std::vector<const StoredPolicyFormat*>& stored_policy_formats() { return formats().all(); }

const StoredPolicyFormat* find_stored_policy_format(std::string_view algorithm) {
  return formats().find(algorithm);
}

}  // namespace testbed
