#include "evolve/policy_file.hpp"

#include "core/error.hpp"
#include "evolve/neat/genome_json.hpp"
#include "evolve/neat/neat_policy.hpp"
#include "sims/task_ids.hpp"
#include "sims/task_registry.hpp"

namespace testbed {

namespace {
void write_file(const std::filesystem::path& file, const char* algorithm, Json policy,
                const std::string& task, int observation_size, int num_actions,
                const Json& training) {
  write_json_file(file, Json{{"format", "testbed-policy"},
                             {"version", kPolicyFileVersion},
                             {"algorithm", algorithm},
                             {"task", task},
                             {"task_id", std::string(task_id(task))},
                             {"observation_size", observation_size},
                             {"num_actions", num_actions},
                             {"policy", std::move(policy)},
                             {"training", training},
                             {"provenance", provenance()}});
}
}  // namespace

std::unique_ptr<Policy> PolicyFile::make_policy() const {
  if (sbb) return sbb->make_policy();
  if (sarsa) return sarsa::frozen_policy(*sarsa);
  return std::make_unique<neat::NeatPolicy>(*neat, neat_encoding, neat_decoding, num_actions);
}

void write_policy_file(const std::filesystem::path& file, const sbb::PolicyModel& model,
                       const std::string& task, int observation_size, int num_actions,
                       const Json& training) {
  write_file(file, "sbb", model.to_json(), task, observation_size, num_actions, training);
}

void write_policy_file(const std::filesystem::path& file, const sarsa::Model& model,
                       const std::string& task, int observation_size, int num_actions,
                       const Json& training) {
  write_file(file, "sarsa", sarsa::model_to_json(model), task, observation_size, num_actions,
             training);
}

void write_policy_file(const std::filesystem::path& file, const neat::Genome& genome,
                       neat::Encoding encoding, neat::Decoding decoding, const std::string& task,
                       int observation_size, int num_actions, const Json& training) {
  Json policy = neat::genome_to_json(genome);
  policy["input_encoding"] = neat::encoding_name(encoding);
  // Written only when not the argmax, which files before the option meant.
  if (decoding != neat::Decoding::argmax) policy["output_decoding"] = neat::decoding_name(decoding);
  write_file(file, "neat", std::move(policy), task, observation_size, num_actions, training);
}

PolicyFile read_policy_file(const std::filesystem::path& file) {
  const std::string src = file.string();
  const Json doc = read_json_file(file);
  check_format(doc, "testbed-policy", kPolicyFileVersion, src);
  PolicyFile p;
  const Json& algorithm = json_field(doc, "algorithm", src);
  if (algorithm != "sbb" && algorithm != "neat" && algorithm != "sarsa")
    json_error(src, "'algorithm' must be \"sbb\", \"neat\" or \"sarsa\"");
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
  const Json& policy = json_field(doc, "policy", src);
  if (p.algorithm == "sbb")
    p.sbb = std::make_shared<const sbb::PolicyModel>(
        sbb::PolicyModel::from_json(policy, p.observation_size, p.num_actions, src));
  else if (p.algorithm == "neat") {
    const Json& e = json_field(policy, "input_encoding", src, "policy: ");
    if (e != "raw" && !(e == "sincos" && p.observation_size == 4))
      json_error(
          src,
          "policy: 'input_encoding' must be \"raw\", or \"sincos\" for a 4-input (acrobot) policy");
    p.neat_encoding = e == "raw" ? neat::Encoding::raw : neat::Encoding::sincos;
    if (policy.contains("output_decoding")) {
      const Json& d = policy["output_decoding"];
      if (d != "argmax" && d != "level")
        json_error(src, "policy: 'output_decoding' must be \"argmax\" or \"level\"");
      p.neat_decoding = d == "level" ? neat::Decoding::level : neat::Decoding::argmax;
    }
    p.neat = std::make_shared<const neat::Genome>(neat::genome_from_json(
        policy, neat::encoded_size(p.neat_encoding, p.observation_size),
        neat::decoded_size(p.neat_decoding, p.num_actions), src, "policy: "));
  } else
    p.sarsa = std::make_shared<const sarsa::Model>(
        sarsa::model_from_json(policy, p.observation_size, p.num_actions, src, "policy: "));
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
