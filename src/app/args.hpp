#pragma once
// A small command-line parser with the project's error conventions: every mistake is a
// UsageError naming the command, the flag and what is allowed (the CLI exits 2).
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace testbed::cli {

class ArgParser {
 public:
  ArgParser(std::string command, std::string summary);

  // --name (no value).
  void flag(const std::string& name, const std::string& help, bool* out);
  // --name VALUE or --name=VALUE; `on_value` runs for each occurrence, in order.
  void option(const std::string& name, const std::string& metavar, const std::string& help,
              std::function<void(const std::string&)> on_value);
  // A positional argument, in declaration order.
  void positional(const std::string& metavar, const std::string& help, std::string* out,
                  bool required);

  // Returns false when --help was asked for (the help text has then been printed).
  bool parse(std::span<const std::string> args);
  std::string help() const;
  const std::string& command() const { return command_; }

 private:
  struct Option {
    std::string name, metavar, help;
    std::function<void(const std::string&)> on_value;  // null for flags
    bool* flag = nullptr;
  };
  struct Positional {
    std::string metavar, help;
    std::string* out;
    bool required;
  };
  std::string command_, summary_;
  std::vector<Option> options_;
  std::vector<Positional> positionals_;
};

// A command with subcommands ("testbed acrobot run", "testbed bench keepaway"): prints
// the list for --help, and names the allowed subcommands when the one given is missing or
// unknown. `run` takes the arguments after the subcommand's name. `kind` is what the
// messages call one ("suite" for crossval's, "benchmark" for bench's).
struct Subcommand {
  std::string_view name;
  std::string_view summary;
  std::function<int(std::span<const std::string> args)> run;
};
int run_subcommand(const std::string& command, std::span<const Subcommand> subcommands,
                   std::span<const std::string> args, std::string_view kind = "subcommand");

// Value parsers for option callbacks; errors name the flag.
double parse_finite(const std::string& flag, const std::string& text);
std::int64_t parse_integer(const std::string& flag, const std::string& text, std::int64_t lo,
                           std::int64_t hi);
std::uint64_t parse_seed(const std::string& flag, const std::string& text);

}  // namespace testbed::cli
