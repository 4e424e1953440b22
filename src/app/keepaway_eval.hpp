#pragma once
// Playing and reporting keepaway episodes with any policy: what `testbed keepaway eval`
// and `testbed eval --task keepaway` share (flags, output, episode log, --record, --rcg).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "app/args.hpp"
#include "app/task_options.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/params.hpp"
#include "trajectory/keepaway.hpp"

namespace testbed::cli {

struct KeepawayEvalOptions {
  long episodes = 500;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string episodes_out, record, rcg;
  std::size_t record_episode = 0;
  bool json = false;
  // Adds --episodes --seed --threads --episodes-out --record --record-episode --rcg --json
  // (keepaway's own flags, --field and the rest, are its TaskCommands::add_flags).
  void add_to(ArgParser& parser);
};

// Plays the episodes (episode i on stream (seed, i)) and prints the report; returns 0.
int run_keepaway_eval(const keepaway::Params& params, const std::string& policy_name,
                      const PolicyFactory& make_policy, const KeepawayEvalOptions& options);

}  // namespace testbed::cli
