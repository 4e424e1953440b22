#include "evolve/arenas/recording.hpp"

#include "evolve/play/baseline_policies.hpp"
#include "evolve/play/rollout.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/doublepole/episode.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed {

PolicyFactory keepaway_baseline_factory(keepaway::Baseline baseline, const keepaway::Params& params,
                                        std::uint64_t seed) {
  return [baseline, params, seed](std::size_t i) -> std::unique_ptr<Policy> {
    return std::make_unique<KeepawayBaselinePolicy>(baseline, params, Rng::stream(seed, {i, 1}));
  };
}

keepaway::KeepawayTrajectory record_keepaway_episode(const keepaway::Params& params,
                                                     const PolicyFactory& make_policy,
                                                     std::uint64_t seed, std::size_t episode,
                                                     const std::string& label) {
  keepaway::KeepawayEpisode e(params);
  keepaway::KeepawayTrajectory trajectory;
  e.record_to(&trajectory);
  const std::unique_ptr<Policy> policy = make_policy(episode);
  rollout(e, *policy, {}, Rng::stream(seed, {episode}));
  trajectory.policy = label;
  return trajectory;
}

acrobot::AcrobotTrajectory record_acrobot_episode(const acrobot::Params& params, Policy& policy,
                                                  const acrobot::State& start, Rng rng,
                                                  const std::string& label) {
  acrobot::AcrobotEpisode episode(params);
  acrobot::AcrobotTrajectory trajectory;
  episode.record_to(&trajectory);
  const auto start_array = start.as_array();
  rollout(episode, policy, start_array, rng);
  trajectory.policy = label;
  return trajectory;
}

doublepole::DoublePoleTrajectory record_doublepole_episode(const doublepole::Params& params,
                                                           Policy& policy,
                                                           std::span<const double> start,
                                                           const std::string& label) {
  doublepole::DoublePoleEpisode episode(params);
  doublepole::DoublePoleTrajectory trajectory;
  episode.record_to(&trajectory);
  rollout(episode, policy, start, Rng(0));
  trajectory.policy = label;
  return trajectory;
}

}  // namespace testbed
