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
  // Adds `flag` VALUE meaning `--set key=VALUE` for each of `keys`.
  void alias(ArgParser& parser, const std::string& flag, const std::vector<std::string>& keys,
             const std::string& metavar, const std::string& help);
  Config build() const;

 private:
  std::string config_file_;
  std::vector<std::pair<std::string, std::string>> assignments_;  // (key=value, source)
};

}  // namespace testbed::cli
