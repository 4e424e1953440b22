#pragma once
// Plays a batch of independent episodes of one task, in parallel, on the training's game
// pool (game_pool.hpp), the one batch evaluator. Episode i resets from the stream (seed, i)
// and gets its policy from make_policy(i), so the outcomes are the same for any thread
// count.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "evolve/play/policy.hpp"
#include "sims/task.hpp"

namespace testbed {

using PolicyFactory = std::function<std::unique_ptr<Policy>(std::size_t episode)>;

std::vector<Outcome> evaluate_episodes(const Task& task, const PolicyFactory& make_policy,
                                       std::size_t episodes, std::uint64_t seed, int threads);

}  // namespace testbed
