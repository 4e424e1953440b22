#include "evolve/arenas/keepaway_session.hpp"

#include <memory>

#include "evolve/play/rollout.hpp"

namespace testbed {

std::vector<Outcome> play_keepaway_session(const keepaway::Params& params,
                                           const PolicyFactory& make_policy, std::uint64_t seed,
                                           std::size_t episodes, const SessionHook& before) {
  keepaway::KeepawayEpisode episode(params);
  episode.set_server_session(true);
  std::vector<Outcome> outcomes;
  outcomes.reserve(episodes);
  for (std::size_t i = 0; i < episodes; ++i) {
    if (before) before(i, episode);
    const std::unique_ptr<Policy> policy = make_policy(i);
    outcomes.push_back(rollout(episode, *policy, {}, Rng::stream(seed, {i})));
  }
  return outcomes;
}

}  // namespace testbed
