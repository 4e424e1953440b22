#include "evolve/play/stored_policy.hpp"

namespace testbed {

// Every learner of evolve/play/learner_list.hpp, in its order.
const std::vector<const StoredPolicyFormat*>& stored_policy_formats() {
#define TESTBED_POLICY_FORMAT(name, Name, id) &k##Name##PolicyFormat,
  static const std::vector<const StoredPolicyFormat*> formats{
      TESTBED_LEARNERS(TESTBED_POLICY_FORMAT)};
#undef TESTBED_POLICY_FORMAT
  return formats;
}

const StoredPolicyFormat* find_stored_policy_format(std::string_view algorithm) {
  for (const StoredPolicyFormat* f : stored_policy_formats())
    if (f->algorithm == algorithm) return f;
  return nullptr;
}

}  // namespace testbed
