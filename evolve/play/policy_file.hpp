#pragma once
// Policy files: JSON, format "testbed-policy", with the task they were trained for, the
// observation and action sizes, the policy itself and its provenance. Nothing that
// varies between equivalent runs (wall time, threads, paths) goes in, so the same
// config and seed give byte-identical files.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/json_file.hpp"
#include "evolve/play/policy.hpp"
#include "evolve/play/stored_policy.hpp"

namespace testbed {

inline constexpr int kPolicyFileVersion = 1;

struct PolicyFile {
  std::string task;       // a registered task's name (sims/task_registry.hpp)
  std::string task_id;    // the versioned id it was trained on; empty in older files
  std::string algorithm;  // a registered learner's name (evolve/play/stored_policy.hpp)
  int observation_size = 0;
  int num_actions = 0;
  Json training;  // seed, config hash, phase, generation, task keys
  std::shared_ptr<const StoredPolicy> policy;

  std::unique_ptr<Policy> make_policy() const { return policy->make_policy(); }
};

// A note for stderr when `p` was trained on another version of its task than this build
// plays ("" when the same, or when the file predates task ids).
std::string task_version_note(const PolicyFile& p, const std::string& source);

void write_policy_file(const std::filesystem::path& file, const StoredPolicy& policy,
                       const std::string& task, int observation_size, int num_actions,
                       const Json& training);

// Validates the whole file (errors name it and the bad entry).
PolicyFile read_policy_file(const std::filesystem::path& file);

// The task keys the policy was trained with, as ("key=value", source) pairs, so an
// evaluation on `task` can set it up as in training (empty for files without them, and
// when `task` is not the one the policy was trained on).
std::vector<std::pair<std::string, std::string>> training_task_keys(const PolicyFile& p,
                                                                    const std::string& source,
                                                                    const std::string& task);

// Throws UserError unless the file was trained for a task of this name and these sizes.
void check_policy_fits(const PolicyFile& p, const std::string& source, const std::string& task,
                       int observation_size, int num_actions);

}  // namespace testbed
