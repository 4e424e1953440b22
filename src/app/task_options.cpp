#include "app/task_options.hpp"

#include "core/error.hpp"

namespace testbed::cli {

void TaskOptions::add_to(ArgParser& parser) {
  parser.option("--config", "FILE", "TOML config file with task parameters",
                [this](const std::string& v) {
                  if (!config_file_.empty()) throw UsageError("--config may be given only once");
                  config_file_ = v;
                });
  parser.option("--set", "KEY=VALUE",
                "override one config key, e.g. --set acrobot.lc=1.0 (repeatable)",
                [this](const std::string& v) { assignments_.emplace_back(v, ""); });
}

void TaskOptions::use_config_file(const std::string& file) {
  if (!config_file_.empty())
    throw UsageError("give the config file once (positional CONFIG or --config, not both)");
  config_file_ = file;
}

void TaskOptions::alias(ArgParser& parser, const std::string& flag,
                        const std::vector<std::string>& keys, const std::string& metavar,
                        const std::string& help) {
  std::string same;
  for (const std::string& key : keys) {
    // append() rather than a + chain: g++ 12 warns falsely (-Wrestrict) on the latter.
    if (!same.empty()) same.append(" ");
    same.append("--set ").append(key).append("=").append(metavar);
  }
  parser.option(flag, metavar, help + " (same as " + same + ")",
                [this, flag, keys](const std::string& v) {
                  for (const std::string& key : keys)
                    assignments_.emplace_back(key + "=" + v, flag + " " + v);
                });
}

Config TaskOptions::build() const { return build({}); }

Config TaskOptions::build(const std::vector<std::pair<std::string, std::string>>& defaults) const {
  Config config = config_file_.empty() ? Config() : Config::load(config_file_);
  for (const auto& [assignment, source] : defaults)
    if (!config.has(assignment.substr(0, assignment.find('=')))) config.set(assignment, source);
  for (const auto& [assignment, source] : assignments_) config.set(assignment, source);
  return config;
}

}  // namespace testbed::cli
