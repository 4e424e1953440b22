#include "evolve/arenas/acrobot_generalisation.hpp"

#include "evolve/play/rollout.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/start_states.hpp"

namespace testbed {

GeneralisationResult acrobot_generalisation(const acrobot::Params& params,
                                            const std::function<std::unique_ptr<Policy>()>& make_policy) {
  acrobot::AcrobotEpisode episode(params);
  // The acrobot is deterministic: the stream is passed for the interface's sake.
  auto play = [&](const acrobot::State& s) {
    const auto start = s.as_array();
    const std::unique_ptr<Policy> policy = make_policy();
    return rollout(episode, *policy, start, Rng(0));
  };
  GeneralisationResult r;
  r.hanging = play(acrobot::hanging());
  double time = 0.0;
  for (const acrobot::State& s : acrobot::generalisation_starts()) {
    const Outcome o = play(s);
    if (!o.success) continue;
    ++r.reached;
    time += o.simulated_s;
    r.solved += o.simulated_s <= acrobot::kGeneralisationLimitS + 1e-9;
  }
  r.mean_time_s = r.reached > 0 ? time / r.reached : 0.0;
  return r;
}

}  // namespace testbed
