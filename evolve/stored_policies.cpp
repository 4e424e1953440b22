#include "evolve/stored_policy.hpp"

namespace testbed {

// The one list of learners whose policies a file can hold.
const std::vector<const StoredPolicyFormat*>& stored_policy_formats() {
  static const std::vector<const StoredPolicyFormat*> formats{&kSbbPolicyFormat, &kNeatPolicyFormat,
                                                              &kSarsaPolicyFormat};
  return formats;
}

const StoredPolicyFormat* find_stored_policy_format(std::string_view algorithm) {
  for (const StoredPolicyFormat* f : stored_policy_formats())
    if (f->algorithm == algorithm) return f;
  return nullptr;
}

}  // namespace testbed
