// testbed eval on the double pole: the benchmark's long test from the standard start and
// its 625-start generalisation test (docs/doublepole.md).
#include <cstdio>

#include "app/task_evals.hpp"
#include "core/json_file.hpp"
#include "evolve/doublepole_tests.hpp"
#include "sims/doublepole/episode.hpp"

namespace testbed::cli {

namespace {

int report(const PolicyFile& file, const doublepole::Params& params, bool json) {
  const int balanced = doublepole_long_test(params, *file.make_policy());
  const int general = doublepole_generalisation(params, [&] { return file.make_policy(); });
  if (json) {
    std::printf("%s\n", Json{{"balanced_decisions", balanced},
                             {"long_test_decisions", doublepole::kLongTest},
                             {"generalisation_solved", general},
                             {"generalisation_starts", 625},
                             {"velocities", params.velocities},
                             {"engine", doublepole::engine_name(params.engine)},
                             {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
    return 0;
  }
  std::printf("doublepole eval: %s velocities, engine %s\n", params.velocities ? "with" : "without",
              std::string(doublepole::engine_name(params.engine)).c_str());
  std::printf(
      "result: balances %d of %d decisions from the standard start; %d of 625 "
      "generalisation starts for %d decisions (%d pass the benchmark)\n",
      balanced, doublepole::kLongTest, general, doublepole::kGeneralisationSteps,
      doublepole::kGeneralisationNeeded);
  return 0;
}

}  // namespace

int eval_doublepole(const EvalRequest& r) {
  const doublepole::Params params = doublepole::read_params(r.reader);
  r.reader.finish();
  check_policy_fits(r.file, r.path, "doublepole", params.velocities ? 6 : 3, params.force_levels);
  if (r.trace) {
    doublepole::DoublePoleEpisode episode(params);
    print_trace(r.file, episode, {}, Rng(0));
    return 0;
  }
  return report(r.file, params, r.options.json);
}

}  // namespace testbed::cli
