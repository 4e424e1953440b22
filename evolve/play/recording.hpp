#pragma once
// Episodes played again with trajectory recording, for `testbed render` and --record:
// each as its evaluation played it (the same start, streams and policy), so the picture
// is of the episode that was scored. For any task whose Episode has record_to(T*).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "core/rng.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "evolve/play/rollout.hpp"

namespace testbed {

namespace detail {
template <class F>
struct RecordedBy;
template <class E, class T>
struct RecordedBy<void (E::*)(T*)> {
  using type = T;
};
}  // namespace detail

// What episode E records: the T of its record_to(T*).
template <class E>
using TrajectoryOf = typename detail::RecordedBy<decltype(&E::record_to)>::type;

// An episode of E from `start` (empty: the task's own) on the stream `rng`; `label` names
// the policy in the trajectory.
template <class E, class Params>
TrajectoryOf<E> record_episode(const Params& params, Policy& policy,
                               std::span<const double> start, Rng rng,
                               const std::string& label) {
  E episode(params);
  TrajectoryOf<E> trajectory;
  episode.record_to(&trajectory);
  rollout(episode, policy, start, rng);
  trajectory.policy = label;
  return trajectory;
}

// Episode i of an evaluate_episodes batch: the world stream (seed, i), the policy
// make_policy(i), the task's own start.
template <class E, class Params>
TrajectoryOf<E> record_batch_episode(const Params& params,
                                     const PolicyFactory& make_policy, std::uint64_t seed,
                                     std::size_t i, const std::string& label) {
  const std::unique_ptr<Policy> policy = make_policy(i);
  return record_episode<E>(params, *policy, {}, Rng::stream(seed, {i}), label);
}

}  // namespace testbed
