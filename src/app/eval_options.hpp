#pragma once
// The options of `testbed eval` and `testbed keepaway eval` that are not config keys: how
// many episodes, their seed and threads, what is written besides the report. A task's
// eval honours those of them its TaskCommands::eval_flags names; eval_command warns of the
// others when given (an error would break scripts that pass one command line to every
// task's policies).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/args.hpp"

namespace testbed::cli {

struct EvalOptions {
  long episodes = 500;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string episodes_out, record, rcg;
  std::size_t record_episode = 0;
  bool json = false;
  bool session = false;  // keepaway: the episodes back to back, as one server run plays them
  std::vector<std::string> given;  // the flags given, in order, for ignored()
  // Adds --episodes --seed --threads --episodes-out --record --record-episode --rcg --json
  // --session
  // (a task's own flags, keepaway's --field and the rest, are its TaskCommands::add_flags).
  void add_to(ArgParser& parser);
  // The flags given that are not `honoured`, in the order given.
  std::vector<std::string> ignored(std::span<const std::string_view> honoured) const;
};

// Every flag EvalOptions adds (keepaway's eval honours them all).
inline constexpr std::string_view kAllEvalFlags[] = {
    "--episodes", "--seed",           "--threads", "--episodes-out",
    "--record",   "--record-episode", "--rcg",     "--json", "--session"};

}  // namespace testbed::cli
