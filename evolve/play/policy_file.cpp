#include "evolve/play/policy_file.hpp"

#include "core/error.hpp"
#include "sims/task_registry.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed {

void write_policy_file(const std::filesystem::path& file, const StoredPolicy& policy,
                       const std::string& task, int observation_size, int num_actions,
                       const Json& training) {
  write_json_file(file, Json{{"format", "testbed-policy"},
                             {"version", kPolicyFileVersion},
                             {"algorithm", std::string(policy.algorithm())},
                             {"task", task},
                             {"task_id", std::string(task_id(task))},
                             {"observation_size", observation_size},
                             {"num_actions", num_actions},
                             {"policy", policy.to_json()},
                             {"training", training},
                             {"provenance", provenance()}});
}

PolicyFile read_policy_file(const std::filesystem::path& file) {
  const std::string src = file.string();
  const Json doc = read_json_file(file);
  check_format(doc, "testbed-policy", kPolicyFileVersion, src);
  PolicyFile p;
  const Json& algorithm = json_field(doc, "algorithm", src);
  const StoredPolicyFormat* format =
      algorithm.is_string() ? find_stored_policy_format(algorithm.get<std::string>()) : nullptr;
  if (format == nullptr) {
    std::string known;
    for (const StoredPolicyFormat* f : stored_policy_formats())
      known += (known.empty() ? "\"" : ", \"") + std::string(f->algorithm) + "\"";
    json_error(src, "'algorithm' must be one of " + known);
  }
  p.algorithm = algorithm.get<std::string>();
  const Json& task = json_field(doc, "task", src);
  if (!task.is_string() || find_task(task.get<std::string>()) == nullptr)
    json_error(src, "'task' must be one of " + task_names());
  p.task = task.get<std::string>();
  p.task_id = read_task_id(doc, p.task, src);  // "" in files written before task ids
  p.observation_size = static_cast<int>(
      json_integer(json_field(doc, "observation_size", src), src, "observation_size", 1, 10000));
  p.num_actions = static_cast<int>(
      json_integer(json_field(doc, "num_actions", src), src, "num_actions", 2, 10000));
  p.policy = format->read(json_field(doc, "policy", src), p.observation_size, p.num_actions, src);
  if (doc.contains("training")) p.training = doc["training"];
  return p;
}

std::string task_version_note(const PolicyFile& p, const std::string& source) {
  if (p.task_id.empty() || p.task_id == task_id(p.task)) return "";
  return "testbed: note: " + source + " was trained on " + p.task_id + "; this build plays " +
         std::string(task_id(p.task)) + ", whose rules differ (see CHANGELOG.md)\n";
}

std::vector<std::pair<std::string, std::string>> training_task_keys(const PolicyFile& p,
                                                                    const std::string& source,
                                                                    const std::string& task) {
  std::vector<std::pair<std::string, std::string>> keys;
  if (task == p.task && p.training.is_object() && p.training.contains("task_config") &&
      p.training["task_config"].is_object())
    for (const auto& [key, value] : p.training["task_config"].items())
      keys.emplace_back(key + "=" + value.dump(), source + ": training.task_config." + key);
  return keys;
}

void check_policy_fits(const PolicyFile& p, const std::string& source, const std::string& task,
                       int observation_size, int num_actions) {
  if (p.task != task || p.observation_size != observation_size || p.num_actions != num_actions)
    throw UserError(source + ": the policy was trained for " + p.task + " with " +
                    std::to_string(p.observation_size) + " inputs and " +
                    std::to_string(p.num_actions) + " actions; this " + task + " task has " +
                    std::to_string(observation_size) + " inputs and " +
                    std::to_string(num_actions) + " actions (set --keepers/--takers to match)");
}

}  // namespace testbed
