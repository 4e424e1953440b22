// testbed tasks [--json]: the registered tasks, their versioned ids and the config keys
// each reads, with their defaults (what --set and a config's [task] table may hold).
#include <cstdio>
#include <variant>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "core/config.hpp"
#include "core/json_file.hpp"
#include "sims/task_registry.hpp"

namespace testbed::cli {

int tasks_command(std::span<const std::string> args) {
  ArgParser parser("testbed tasks",
                   "Lists the tasks this build has: name, versioned id (recorded in policy\n"
                   "files, trajectories and results) and the config keys each reads, with\n"
                   "their defaults.");
  bool json = false;
  parser.flag("--json", "print JSON instead of text", &json);
  if (!parser.parse(args)) return 0;
  Json all = Json::array();
  for (const TaskInfo* t : registered_tasks()) {
    Json options = Json::object();
    for (const auto& [key, value] : task_defaults(*t))
      std::visit([&](const auto& v) { options[key] = v; }, value);
    all.push_back({{"name", std::string(t->name)},
                   {"id", std::string(t->id)},
                   {"summary", std::string(t->summary)},
                   {"options", options}});
  }
  if (json) {
    std::printf("%s\n", all.dump(2).c_str());
    return 0;
  }
  for (const Json& t : all) {
    std::printf("%s (%s): %s\n", t["name"].get<std::string>().c_str(),
                t["id"].get<std::string>().c_str(), t["summary"].get<std::string>().c_str());
    for (const auto& [key, value] : t["options"].items())
      std::printf("  %-28s default %s\n", key.c_str(), value.dump().c_str());
  }
  return 0;
}

}  // namespace testbed::cli
