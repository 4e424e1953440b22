// testbed eval on keepaway: the same report as `keepaway eval`.
#include "app/task_evals.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed::cli {

int eval_keepaway(const EvalRequest& r) {
  const keepaway::Params params = keepaway::read_params(r.reader);
  r.reader.finish();
  check_policy_fits(r.file, r.path, "keepaway", params.num_state_vars(), params.keepers);
  if (r.trace) {
    keepaway::KeepawayEpisode episode(params);
    print_trace(r.file, episode, {}, Rng::stream(r.options.seed, {0}));
    return 0;
  }
  return run_keepaway_eval(
      params, r.path, [&](std::size_t) { return r.file.make_policy(); }, r.options);
}

}  // namespace testbed::cli
