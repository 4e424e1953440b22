// testbed learners [--json]: the registered learners, their versioned ids, the tasks each
// trains on, its levels and the config keys it reads, with their defaults (keys a task adds
// are listed under that task).
#include <cstdio>
#include <variant>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "core/json_file.hpp"
#include "evolve/training/training_learner.hpp"
#include "evolve/training/training_task.hpp"

namespace testbed::cli {

namespace {

Json learner_json(const run::TrainingLearner& l) {
  Json tasks = Json::array(), per_task = Json::object();
  for (const run::TrainingTask* t : run::training_tasks()) {
    if (!run::trains_on(l, *t)) continue;
    tasks.push_back(std::string(t->name));
    Json keys = Json::object();
    for (const auto& [key, value] : run::learner_defaults(l, *t))
      std::visit([&](const auto& v) { keys[key] = v; }, value);
    per_task[std::string(t->name)] = keys;
  }
  // The keys every task shares are the learner's; the rest are a task's.
  Json options = Json::object();
  if (!per_task.empty())
    for (const auto& [key, value] : per_task.begin()->items()) {
      bool everywhere = true;
      for (const auto& [task, keys] : per_task.items())
        everywhere = everywhere && keys.contains(key) && keys[key] == value;
      if (everywhere) options[key] = value;
    }
  Json task_options = Json::object();
  for (const auto& [task, keys] : per_task.items())
    for (const auto& [key, value] : keys.items())
      if (!options.contains(key)) task_options[task][key] = value;
  return {{"name", std::string(l.name)},
          {"id", std::string(l.id)},
          {"summary", std::string(l.summary)},
          {"tasks", tasks},
          {"levels", {{"default", l.default_levels}, {"max", l.max_levels}}},
          {"policy_algorithm", std::string(l.policy_format->algorithm)},
          {"options", options},
          {"task_options", task_options}};
}

}  // namespace

int learners_command(std::span<const std::string> args) {
  ArgParser parser("testbed learners",
                   "Lists the learners this build has (train.algorithm's values): name,\n"
                   "versioned id, the tasks it trains on, its levels, and the config keys it\n"
                   "reads with their defaults (keys a task adds, under that task).");
  bool json = false;
  parser.flag("--json", "print JSON instead of text", &json);
  if (!parser.parse(args)) return 0;
  Json all = Json::array();
  for (const run::TrainingLearner* l : run::training_learners()) all.push_back(learner_json(*l));
  if (json) {
    std::printf("%s\n", all.dump(2).c_str());
    return 0;
  }
  for (const Json& l : all) {
    std::string tasks;
    for (const Json& t : l["tasks"]) tasks += (tasks.empty() ? "" : ", ") + t.get<std::string>();
    std::printf("%s (%s): %s\n  tasks: %s; levels: %d (at most %d)\n",
                l["name"].get<std::string>().c_str(), l["id"].get<std::string>().c_str(),
                l["summary"].get<std::string>().c_str(), tasks.c_str(),
                l["levels"]["default"].get<int>(), l["levels"]["max"].get<int>());
    for (const auto& [key, value] : l["options"].items())
      std::printf("  %-32s default %s\n", key.c_str(), value.dump().c_str());
    for (const auto& [task, keys] : l["task_options"].items())
      for (const auto& [key, value] : keys.items())
        std::printf("  %-32s default %s (%s only)\n", key.c_str(), value.dump().c_str(),
                    task.c_str());
  }
  return 0;
}

}  // namespace testbed::cli
