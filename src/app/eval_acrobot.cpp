// testbed eval on the acrobot: decisions from hanging and the share of the 100
// generalisation starts solved within 20 s (seed 001).
#include <cstdio>

#include "app/task_evals.hpp"
#include "core/json_file.hpp"
#include "evolve/acrobot_generalisation.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/start_states.hpp"

namespace testbed::cli {

namespace {

int report(const PolicyFile& file, const acrobot::Params& params, bool json) {
  const GeneralisationResult g = acrobot_generalisation(params, [&] { return file.make_policy(); });
  const int solved = g.solved, reached = g.reached;
  const Outcome& h = g.hanging;
  if (json) {
    std::printf("%s\n", Json{{"hanging_solved", h.success},
                             {"hanging_decisions", h.decisions},
                             {"hanging_time_s", h.simulated_s},
                             {"generalisation_solved", g.solved_share()},
                             {"generalisation_reached", reached / 100.0},
                             {"generalisation_mean_time_s", g.mean_time_s},
                             {"engine", acrobot::engine_name(params.engine)},
                             {"case", params.case_id},
                             {"provenance", provenance()}}
                            .dump(2)
                            .c_str());
    return 0;
  }
  std::printf("acrobot eval: engine %s, case %d\n",
              std::string(acrobot::engine_name(params.engine)).c_str(), params.case_id);
  std::printf("result: from hanging %s in %lld decisions (%.2f s)\n",
              h.success ? "goal reached" : "goal not reached", static_cast<long long>(h.decisions),
              h.simulated_s);
  std::printf(
      "        generalisation starts solved within %.0f s: %d of 100 (%d reached at all, mean time "
      "%.2f s)\n",
      acrobot::kGeneralisationLimitS, solved, reached, g.mean_time_s);
  return 0;
}

}  // namespace

int eval_acrobot(const EvalRequest& r) {
  const acrobot::Params params = acrobot::read_params(r.reader);
  r.reader.finish();
  check_policy_fits(r.file, r.path, "acrobot", 4, acrobot::kNumActions);
  if (r.trace) {
    acrobot::AcrobotEpisode episode(params);
    print_trace(r.file, episode, acrobot::hanging().as_array(), Rng(0));
    return 0;
  }
  return report(r.file, params, r.options.json);
}

}  // namespace testbed::cli
