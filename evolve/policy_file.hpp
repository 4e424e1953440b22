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
#include "evolve/neat/genome.hpp"
#include "evolve/neat/neat_policy.hpp"
#include "evolve/policy.hpp"
#include "evolve/sarsa/sarsa_model.hpp"
#include "evolve/sbb/policy_model.hpp"

namespace testbed {

inline constexpr int kPolicyFileVersion = 1;

struct PolicyFile {
  std::string task;       // "keepaway" | "acrobot"
  std::string task_id;    // the versioned id it was trained on; empty in older files
  std::string algorithm;  // "sbb" | "neat" | "sarsa"
  int observation_size = 0;
  int num_actions = 0;
  Json training;                                // seed, config hash, phase, generation, task keys
  std::shared_ptr<const sbb::PolicyModel> sbb;  // one of these three is set
  std::shared_ptr<const neat::Genome> neat;
  neat::Encoding neat_encoding = neat::Encoding::raw;
  neat::Decoding neat_decoding = neat::Decoding::argmax;
  std::shared_ptr<const sarsa::Model> sarsa;  // the value function, frozen

  std::unique_ptr<Policy> make_policy() const;
};

// A note for stderr when `p` was trained on another version of its task than this build
// plays ("" when the same, or when the file predates task ids).
std::string task_version_note(const PolicyFile& p, const std::string& source);

void write_policy_file(const std::filesystem::path& file, const sbb::PolicyModel& model,
                       const std::string& task, int observation_size, int num_actions,
                       const Json& training);
void write_policy_file(const std::filesystem::path& file, const neat::Genome& genome,
                       neat::Encoding encoding, neat::Decoding decoding, const std::string& task,
                       int observation_size, int num_actions, const Json& training);
void write_policy_file(const std::filesystem::path& file, const sarsa::Model& model,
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
