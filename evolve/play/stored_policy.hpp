#pragma once
// What a policy file stores, whatever learned it. Each learner of learner_list.hpp
// defines a StoredPolicyFormat (its "algorithm" name and a reader) in its
// <name>_stored_policy.cpp and implements StoredPolicy: its JSON, a Policy to play it, a
// traced Policy for `eval --trace`, and what `testbed inspect` shows. Policy files, eval
// and inspect reach a learner's policies only through this.
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/json_file.hpp"
#include "evolve/play/learner_list.hpp"
#include "evolve/play/policy.hpp"

namespace testbed {

class StoredPolicy {
 public:
  virtual ~StoredPolicy() = default;
  virtual std::string_view algorithm() const = 0;  // the file's "algorithm"
  virtual Json to_json() const = 0;                // the file's "policy"
  virtual std::unique_ptr<Policy> make_policy() const = 0;
  // A policy that prints to stdout, as it decides, what made each decision (bids and
  // winners, output activations), in lines of its own after the state line.
  virtual std::unique_ptr<Policy> make_traced_policy() const = 0;
  // Lines for `testbed inspect` about its structure (each "  ..." and a newline).
  virtual std::string describe() const = 0;
  // Its size by named counts (SBB: symbionts and instructions over every level; NEAT:
  // nodes and links), as reports compare the complexity of champions (seed 001 Fig. 6).
  virtual std::vector<std::pair<std::string, double>> sizes() const = 0;
  // Its structure as a Graphviz graph, or "" when it has none.
  virtual std::string dot() const = 0;
  // What it is, for messages ("a Sarsa value function").
  virtual std::string_view kind() const = 0;
};

struct StoredPolicyFormat {
  std::string_view algorithm;
  // Validates `policy` (errors name `source` and the entry) for these sizes.
  std::shared_ptr<const StoredPolicy> (*read)(const Json& policy, int observation_size,
                                              int num_actions, const std::string& source);
};

// StoredPolicyFormat::read for a learner whose policy JSON `from_json(policy,
// observation_size, num_actions, source)` reads into a Model, which a Stored (a
// StoredPolicy over a shared Model) holds.
template <class Stored, class Model, auto from_json>
std::shared_ptr<const StoredPolicy> read_stored(const Json& policy, int observation_size,
                                                int num_actions, const std::string& source) {
  return std::make_shared<Stored>(
      std::make_shared<const Model>(from_json(policy, observation_size, num_actions, source)));
}

// Every learner's format, in the order messages list them.
const std::vector<const StoredPolicyFormat*>& stored_policy_formats();
// nullptr when no learner has that name.
const StoredPolicyFormat* find_stored_policy_format(std::string_view algorithm);

// A shared_ptr that does not own `x`: a learner writes its live model without a copy.
template <class T>
std::shared_ptr<const T> borrowed(const T& x) {
  return std::shared_ptr<const T>(std::shared_ptr<const void>(), &x);
}

// kSbbPolicyFormat, ...: each learner's format, defined in its own folder.
#define TESTBED_DECLARE_POLICY_FORMAT(name, Name, id) extern const StoredPolicyFormat k##Name##PolicyFormat;
TESTBED_LEARNERS(TESTBED_DECLARE_POLICY_FORMAT)
#undef TESTBED_DECLARE_POLICY_FORMAT

}  // namespace testbed
