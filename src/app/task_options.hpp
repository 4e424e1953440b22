#pragma once
// --config FILE and --set KEY=VALUE for every subcommand that runs a task, plus named
// flags (--engine, --case, ...) that are shorthand for one key. The file is read first;
// --set and named flags then apply in command-line order, so the last one given wins.
#include <string>
#include <utility>
#include <vector>

#include "app/args.hpp"
#include "core/config.hpp"

namespace testbed::cli {

class TaskOptions {
 public:
  void add_to(ArgParser& parser);
  // The config file given another way (a positional argument); --config then conflicts.
  void use_config_file(const std::string& file);
  // Adds `flag` VALUE meaning `--set key=VALUE` for each of `keys`.
  void alias(ArgParser& parser, const std::string& flag, const std::vector<std::string>& keys,
             const std::string& metavar, const std::string& help);
  // Adds `--set key=value` on behalf of a flag (`source` names it in messages).
  void assign(const std::string& assignment, const std::string& source) {
    assignments_.emplace_back(assignment, source);
  }
  Config build() const;
  // As build(), with `defaults` ("key=value", source) for the keys the config file does
  // not set; flags then override both.
  Config build(const std::vector<std::pair<std::string, std::string>>& defaults) const;
  // True when no --config, --set or named flag was given.
  bool empty() const { return config_file_.empty() && assignments_.empty(); }

 private:
  std::string config_file_;
  std::vector<std::pair<std::string, std::string>> assignments_;  // (key=value, source)
};

}  // namespace testbed::cli
