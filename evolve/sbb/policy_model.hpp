#pragma once
// A standalone SBB policy: one root host and, for a hierarchical one, the library hosts
// below it that its members can reach, with their symbionts. This is what a policy file
// holds (format "testbed-policy", algorithm "sbb"), and what `testbed eval` replays.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"
#include "evolve/sbb/model.hpp"
#include "evolve/sbb/team.hpp"

namespace testbed::sbb {

inline constexpr int kPolicyFormatVersion = 1;

class PolicyModel {
 public:
  // levels[0] atomic ... levels.back() holds the root. Level l >= 1 symbiont actions
  // index levels[l - 1].hosts.
  PolicyModel(std::vector<Population> levels, Id root);
  PolicyModel(PolicyModel&&) = default;
  PolicyModel(const PolicyModel&) = delete;

  // The root host of `top` with what it reaches in `libraries` (libraries[l] is level
  // l); libraries are trimmed to the reachable hosts and actions renumbered to match.
  static PolicyModel extract(const Population& top, Id root, std::span<const Population> libraries);

  int level() const { return static_cast<int>(levels_.size()) - 1; }
  Id root() const { return root_; }
  const std::vector<Population>& levels() const { return levels_; }
  std::unique_ptr<SbbPolicy> make_policy() const;

  // The policy part of a policy file (no format header or provenance).
  Json to_json() const;
  // Validates every size, index, instruction and action; errors name `source`.
  static PolicyModel from_json(const Json& doc, int inputs, int num_actions,
                               std::string_view source);

 private:
  std::vector<Population> levels_;
  Id root_;
  std::vector<std::vector<Team>> libraries_;  // compiled levels below the root
  Team root_team_;
};

}  // namespace testbed::sbb
